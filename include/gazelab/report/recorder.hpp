#pragma once
// Writes what happened in a run, frame by frame: log.csv and the side-by-side video of the eyes.

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/core/camera.hpp"
#include "gazelab/core/joint.hpp"
#include "gazelab/core/worker.hpp"

namespace cv {
class VideoWriter;
}

namespace gazelab {

struct LogRow {
  double t = 0.0;
  std::vector<double> command;                           // per role, rad (NaN: never commanded)
  std::vector<double> position;                          // per role, rad
  std::vector<std::optional<Eigen::Vector2d>> truth;     // per camera, pixels
  std::vector<std::optional<Eigen::Vector2d>> estimate;  // per camera, pixels
  std::vector<double> extra;                             // the extra columns, in their order
};

// A copy of a frame with the video's markers: the image centre (blue cross), the truth (green cross) and the
// estimate (red tilted cross), where there are ones.
cv::Mat marked(const Frame& frame, const Target* estimate);

class Recorder {
 public:
  // joints: the logged joints, in column order; cameras: each camera's column prefix (the head's log_prefix:
  // left -> left_truth_x). extra: names of further columns (tracker diagnostics, gaze errors, ...), written after the
  // fixed ones.
  Recorder(const std::filesystem::path& dir, std::vector<JointName> roles, std::vector<std::string> cameras, double fps,
           bool video, std::vector<std::string> extra = {});
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  void write(const LogRow& row);
  // Adds the eyes side by side: blue cross at the image centre, green at the truth, red at the estimate.
  void video_frame(const std::vector<Frame>& frames, const std::vector<Target>& estimates);
  void finish();  // flushes and closes; throws std::runtime_error when a write failed

 private:
  std::filesystem::path dir_;
  std::vector<JointName> roles_;
  size_t cameras_;
  size_t extra_;
  double fps_;
  bool video_;
  std::FILE* csv_ = nullptr;
  void encode(const std::vector<Frame>& frames, const std::vector<Target>& estimates);  // on the encoder's thread

  std::string line_;
  // Video frames are marked and composed on a worker thread and encoded there, in order: off the loop's path.
  std::unique_ptr<cv::VideoWriter> writer_;
  std::unique_ptr<OrderedWorker> encoder_;  // after writer_: it finishes its jobs before the writer goes
};

}  // namespace gazelab
