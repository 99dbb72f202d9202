#pragma once
// Real camera sources through OpenCV's VideoCapture: V4L2 devices, or video files and image sequences (a sim
// run's frames/%06d.png plays back this way). Frames carry timestamps and no ground truth.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "gazelab/core/camera.hpp"

namespace cv {
class VideoCapture;
}

namespace gazelab {

class VideoCameras : public Cameras {
 public:
  // sources: one per camera, named by names (the head's cameras, in order). devices: V4L2 (timestamps from the steady
  // clock) or files (from the file's own clock). Frames are resized to width x height; K comes from the vertical field
  // of view fovy (rad).
  VideoCameras(const std::vector<std::string>& sources, std::vector<std::string> names, bool devices, int width,
               int height, double fps, double fovy);
  ~VideoCameras() override;
  std::vector<std::string> names() const override;
  // One frame from each source; empty when a file has ended. Throws std::runtime_error when a device fails.
  std::vector<Frame> grab(double t) override;

 private:
  std::vector<std::unique_ptr<cv::VideoCapture>> captures_;
  std::vector<std::string> sources_;
  std::vector<std::string> names_;
  bool devices_;
  int width_, height_;
  double fps_;
  Intrinsics K_;
  long frame_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace gazelab
