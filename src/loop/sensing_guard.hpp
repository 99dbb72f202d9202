#pragma once
// Faults in sensing, injected into a run and guarded against: a camera that freezes (hands over its last frame
// again) or stops (hands over nothing), a tracker whose estimate is not a number, a gyro sample off by a spike. The
// guard looks at what the sensors deliver, never at what was injected: a frame no newer than the camera's last one,
// a frame that did not come, an estimate that is not finite, a gyro sample further from the last good one than the
// head can turn in one sample period. It keeps such data from the trackers and the controller (the loop holds the
// head) and counts all of it, guard on or off, for summary.json.

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "gazelab/core/camera.hpp"
#include "gazelab/scenario/scenario.hpp"
#include "gazelab/vision/tracker.hpp"

namespace gazelab::detail {

class SensingGuard {
 public:
  explicit SensingGuard(const Scenario& s);

  // This frame's images: the camera faults go in, then each camera due this frame (fresh) is checked; one that
  // gave a frame no newer than its last, or none, is (with the guard on) not fresh: its tracker does not see it.
  // rendered: per camera, whether its image was made (simulation renders only the images something reads; a frame
  // left without one on purpose is not missing); empty: every camera's was.
  void cameras(std::vector<Frame>& images, std::vector<bool>& fresh, double t, const std::vector<bool>& rendered = {});
  // The trackers' answers: the nan faults go in, then an answer that is not finite becomes (guard on) no answer.
  void targets(std::vector<Target>& targets, double t);
  // The controller sits this frame out: the dominant camera was due and gave nothing new, or its tracker nothing
  // finite. Call held() when it did.
  bool hold() const { return guard_ && hold_; }
  void held() { ++held_frames_; }

  // A gyro sample (rad/s) at t: the spike goes in, then the check; returns the sample to use (the last good one in
  // place of a glitch).
  Eigen::Vector3d gyro(const Eigen::Vector3d& w, double t, double rate, double noise);
  void gyro_missing() { ++gyro_missing_; }  // a sample due that never came

  nlohmann::ordered_json report() const;

 private:
  bool active(const SensingFault& f, double t) const { return t >= f.at - 1e-9 && t < f.at + f.seconds - 1e-9; }

  const Scenario& s_;
  bool guard_;
  size_t dominant_;
  std::vector<size_t> fault_camera_;        // per fault, the camera it hits
  std::vector<long> fault_hits_;            // per fault, the frames it hit
  std::vector<std::optional<Frame>> last_;  // per camera, its last frame before a fault (cameras with faults only)
  std::vector<bool> missing_;               // per camera, this frame: nothing came
  std::vector<double> last_t_;              // per camera, the time of its last new frame
  bool hold_ = false;
  long stale_ = 0, missing_frames_ = 0, nan_ = 0, held_frames_ = 0;
  // The gyro.
  std::optional<Eigen::Vector3d> gyro_good_, gyro_raw_;
  int rejected_in_row_ = 0;
  long spike_hits_ = 0, gyro_spikes_ = 0, gyro_repeated_ = 0, gyro_missing_ = 0;
};

}  // namespace gazelab::detail
