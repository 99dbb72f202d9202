#pragma once
// Runs trackers over a run folder's recorded left-eye frames and scores each against the recorded ground truth.

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "gazelab/report/tracking_metrics.hpp"

namespace gazelab {

struct ReplayResult {
  std::string tracker;
  TrackingScore score;
  double ms_per_frame = 0.0;
};

// Trackers: democratic (with the run's own tracker settings where it used one), truth, csrt, kcf, mil.
// Throws ConfigError for a run without recorded frames or an unknown tracker name.
// `progress`, when given, hears what it is doing: the frames it read, each tracker as it starts and ends.
std::vector<ReplayResult> replay(const std::filesystem::path& run_dir, const std::vector<std::string>& trackers,
                                 std::ostream* progress = nullptr);

}  // namespace gazelab
