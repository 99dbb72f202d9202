#pragma once
// The research baseline that separates perception from control: it reports the simulator's ground truth,
// optionally with Gaussian pixel noise and a processing delay.

#include <cstdint>
#include <deque>

#include "gazelab/core/rng.hpp"
#include "gazelab/vision/tracker.hpp"

namespace gazelab {

struct TruthTrackerOptions {
  double noise_px = 0.0;      // standard deviation per axis
  double delay = 0.0;         // s: the answer for a frame is the truth of the newest frame at least this old
  bool every_camera = false;  // one per camera (a stereo controller), not only the dominant camera's
  // Where the target projects even outside the image (in front of the camera): a sensor without a frame's edge,
  // for studying a loop's stability far from where the target stays in view.
  bool beyond_image = false;
};

class TruthTracker : public Tracker {
 public:
  TruthTracker(TruthTrackerOptions options, std::uint64_t seed);
  std::string name() const override { return "truth"; }
  Target track(const Frame& frame) override;
  bool reads_images() const override { return false; }  // the frame's truth is all it looks at

 private:
  TruthTrackerOptions options_;
  Rng rng_;
  std::deque<std::pair<double, Target>> history_;
};

}  // namespace gazelab
