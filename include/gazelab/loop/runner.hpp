#pragma once
// The loop: one for simulation, emulated and real hardware. A clock (lockstep or wall), the head's cameras, the
// trackers, the controller and the actuators behind their delay line and safety layer, recorded into a run folder.

#include <atomic>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gazelab/report/recorder.hpp"
#include "gazelab/scenario/rig.hpp"
#include "gazelab/scenario/scenario.hpp"

namespace gazelab {

class World;
class Tracker;

// What the loop saw and did at one camera frame, for observers (tests, live metrics).
struct FrameRecord {
  const LogRow& row;                    // what log.csv is written from (radians and pixels; the file has degrees)
  const std::vector<JointName>& roles;  // the order of row.command and row.position
  const std::vector<Frame>& frames;     // the cameras' images with ground truth
  const std::vector<Target>& targets;
  const std::vector<std::string>& extra_names;  // the names of row.extra
  World* world = nullptr;            // the simulated world at this frame (none on real cameras), for drawing it
  const Tracker* tracker = nullptr;  // the dominant camera's tracker, for its inner pictures
};

struct RunOptions {
  std::filesystem::path
      out_dir;                // new (or an empty folder reserved for it); written as OUT.partial, renamed when complete
  bool progress = false;      // a progress line on stderr
  bool report = false;        // build metrics.json, pictures and report.html at the end
  bool metrics_only = false;  // with report: metrics.json alone (sweep points)
  std::function<void(const FrameRecord&)> on_frame = nullptr;  // called after each frame is recorded
  // Whether on_frame looks at the frames' images (the viewer does). False lets a simulated run skip rendering the
  // cameras whose images nothing else reads.
  bool observer_reads_images = true;
  // Called once when the loop is done (or failed), before the world and its renderer go: what an observer drew
  // with them is freed here.
  std::function<void()> on_end = nullptr;
  const std::atomic<bool>* interrupt = nullptr;  // set (Ctrl-C): rest pose, then a complete, shorter run folder
  // Fault injection for tests: at this simulated time an emulated board's line is cut (its pty end closes).
  double unplug_at = std::numeric_limits<double>::infinity();
};

struct RunSummary {
  double sim_seconds = 0.0;
  double wall_seconds = 0.0;
  long frames = 0;
  double real_time_factor = 0.0;       // sim_seconds / wall_seconds, set-up included
  double setup_seconds = 0.0;          // model compile, GL context, stimuli: before the first frame
  double loop_real_time_factor = 0.0;  // sim_seconds over the loop's own wall time
  long physics_steps = 0;
  long rendered_images = 0;  // camera images rendered (simulation: only those something reads)
  std::string renderer;
  std::vector<std::pair<std::string, double>> stage_seconds;      // loop wall time by stage, in loop order
  std::vector<std::pair<std::string, double>> stage_p95_seconds;  // each stage's 95th percentile over its laps
  std::string note;  // "interrupted", or "stopped: <why>" when the loop failed (the head was sent to rest)
  // A serial board's line: the faults injected (with what each hit), what the backend (host) and the emulated board
  // (device) noticed, by name, and whether the rest pose went out at the end ("sent", or "not sent: <why>").
  struct Line {
    std::vector<std::pair<LineFault, FaultyTransport::Hits>> faults;
    std::map<std::string, long> host, device;
    std::string rest;
    // A run the line stopped, in simulation: the head's fastest joint after it ran on for 0.5 s with what the
    // emulated board made of it (at rest: about 0).
    std::optional<double> top_speed_after_deg_s;
  };
  std::optional<Line> line;
  // Faults in sensing (JSON, summary.json's sensing section): those injected and what each hit, what the guard
  // found (stale and missing frames, estimates that are not numbers, gyro glitches, repeats and gaps) and the
  // frames the loop held the head for.
  std::string sensing;
};

// A run that something stopped early says so in its note: "stopped: " and what stopped it.
inline constexpr std::string_view stopped_prefix = "stopped: ";
inline bool stopped_early(const std::string& note) { return note.starts_with(stopped_prefix); }

// A scenario and its rig as `gazelab run` loads them: the settings, then the seed (when >= 0) and the rig file (when
// not empty) applied, the rig checked against the scenario (check_rig).
struct ScenarioAndRig {
  Scenario scenario;
  Rig rig;
};
ScenarioAndRig load_for_run(const std::string& file, const std::vector<std::string>& sets, const std::string& rig,
                            long long seed);

// Checks that the rig can drive what the scenario asks: every joint it maps is the head's, every joint the
// controller needs is mapped, the backend suits the cameras. Throws ConfigError naming the rig file and key.
void check_rig(const Scenario& scenario, const Rig& rig);

// A run folder being made: OUT.partial with the scenario, the rig and the head as they ran (written at once), renamed
// to OUT by complete() once the loop has written its data; removed when destroyed incomplete. Throws ConfigError
// for a rig that cannot drive the scenario, std::invalid_argument for an OUT that exists and is not empty.
class RunFolder {
 public:
  RunFolder(const Scenario& scenario, const Rig& rig, const std::filesystem::path& out);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  const std::filesystem::path& partial() const { return partial_; }  // where the loop writes
  const std::filesystem::path& out() const { return out_; }
  // summary.json, the report when options.report, and the rename. A run that stopped early, or whose report
  // failed, throws after the rename (the folder is complete).
  void complete(const RunSummary& summary, const RunOptions& options);

 private:
  const Scenario& scenario_;
  const Rig& rig_;
  std::filesystem::path out_, partial_;
  bool completed_ = false;
};

// Runs a scenario to its end. Any error in the loop sends the head to rest, still leaves a complete run folder
// (summary.json's note says why) and then throws; an interrupt ends the run early with a rest pose. Errors before
// the loop starts remove the partial folder.
RunSummary run_scenario(const Scenario& scenario, const Rig& rig, const RunOptions& options);

}  // namespace gazelab
