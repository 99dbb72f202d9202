#include "gazelab/scenario/replay.hpp"

#include <chrono>
#include <memory>

#include "gazelab/core/error.hpp"
#include "gazelab/report/frame_archive.hpp"
#include "gazelab/scenario/scenario.hpp"
#include "gazelab/vision/democratic_tracker.hpp"
#include "gazelab/vision/opencv_tracker.hpp"
#include "gazelab/vision/truth_tracker.hpp"

namespace gazelab {

std::vector<ReplayResult> replay(const std::filesystem::path& run_dir, const std::vector<std::string>& trackers) {
  for (const auto& name : trackers)
    if (name != "democratic" && name != "truth" && !OpenCvTracker::known(name))
      throw ConfigError("--tracker", 0, name, "unknown tracker (democratic, truth, csrt, kcf, mil)");
  const std::vector<Frame> frames = read_frame_archive(run_dir / "frames");
  DemocraticOptions di;
  if (std::filesystem::exists(run_dir / "scenario.yaml")) {
    const Scenario s = load_scenario(run_dir / "scenario.yaml");
    if (s.tracker.type == "democratic") di = s.tracker.democratic;
  }
  std::vector<std::optional<Eigen::Vector2d>> truth;
  for (const Frame& f : frames)
    truth.push_back(f.truth && f.truth->in_view ? std::optional(f.truth->pixel) : std::nullopt);

  std::vector<ReplayResult> results;
  for (const auto& name : trackers) {
    std::unique_ptr<Tracker> tracker;
    if (name == "democratic")
      tracker = std::make_unique<DemocraticTracker>(di);
    else if (name == "truth")
      tracker = std::make_unique<TruthTracker>(TruthTrackerOptions{}, 1);
    else
      tracker = std::make_unique<OpenCvTracker>(name);
    std::vector<std::optional<Eigen::Vector2d>> estimate;
    double seconds = 0;
    for (const Frame& f : frames) {
      const auto start = std::chrono::steady_clock::now();
      const Target t = tracker->track(f);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      estimate.push_back(t.valid ? std::optional(t.pixel) : std::nullopt);
    }
    results.push_back({name, score_tracking(estimate, truth), frames.empty() ? 0.0 : 1000.0 * seconds / frames.size()});
  }
  return results;
}

}  // namespace gazelab
