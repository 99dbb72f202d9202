#include "gazelab/tools/replay.hpp"

#include <chrono>
#include <memory>

#include "gazelab/core/error.hpp"
#include "gazelab/report/frame_archive.hpp"
#include "gazelab/scenario/components.hpp"
#include "gazelab/scenario/scenario.hpp"

namespace gazelab {

std::vector<ReplayResult> replay(const std::filesystem::path& run_dir, const std::vector<std::string>& trackers,
                                 std::ostream* progress) {
  // Every name is checked (against the registry, whose message lists the known ones) before any work.
  std::vector<ComponentChoice> defaults;
  for (const auto& name : trackers) {
    try {
      defaults.push_back(default_component(ComponentKind::tracker, name));
    } catch (const std::invalid_argument& e) {
      throw ConfigError("--tracker", 0, name, e.what());
    }
  }
  if (!std::filesystem::exists(run_dir / "scenario.yaml"))
    throw ConfigError(run_dir.string(), 0, "", "not a run folder (no scenario.yaml)");
  const Scenario s = load_scenario(run_dir / "scenario.yaml");
  const auto& camera = s.head.dominant();
  const std::vector<Frame> frames = read_frame_archive(run_dir / "frames" / camera.name);
  if (progress)
    *progress << "replay: " << frames.size() << " frames of " << camera.name << " from " << run_dir.string() << "\n";
  std::vector<std::optional<Eigen::Vector2d>> truth;
  for (const Frame& f : frames) truth.push_back(f.truth_pixel());

  std::vector<ReplayResult> results;
  for (const auto& fresh : defaults) {
    const std::string& name = fresh.type;
    // The run's own tracker keeps the run's settings; any other starts from its defaults.
    const ComponentChoice& choice = name == s.tracker.type ? s.tracker : fresh;
    const TrackerContext ctx{.camera = 0, .width = s.cameras.width, .height = s.cameras.height, .seed = 1};
    std::unique_ptr<Tracker> tracker = make_tracker(choice, ctx);
    if (progress) *progress << "  " << name << " ..." << std::flush;
    std::vector<std::optional<Eigen::Vector2d>> estimate;
    double seconds = 0;
    for (const Frame& f : frames) {
      const auto start = std::chrono::steady_clock::now();
      const Target t = tracker->track(f);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      estimate.push_back(t.valid ? std::optional(t.pixel) : std::nullopt);
    }
    results.push_back({name, score_tracking(estimate, truth), frames.empty() ? 0.0 : 1000.0 * seconds / frames.size()});
    if (progress) *progress << " " << seconds << " s\n";
  }
  return results;
}

}  // namespace gazelab
