#pragma once
// OpenCV's single-object trackers (CSRT, KCF from opencv_contrib; MIL) behind the Tracker interface, as peers to
// compare against. They need a box to start from: the first frame's ground truth.

#include <memory>
#include <string>

#include "gazelab/vision/tracker.hpp"

namespace cv {
class Tracker;
}

namespace gazelab {

class OpenCvTracker : public Tracker {
 public:
  // kind: csrt, kcf or mil; throws std::invalid_argument otherwise.
  explicit OpenCvTracker(const std::string& kind);
  ~OpenCvTracker() override;
  std::string name() const override { return kind_; }
  // The first frame with ground truth in view initialises the tracker on the truth's box.
  Target track(const Frame& frame) override;

  static bool known(const std::string& kind);

 private:
  std::string kind_;
  cv::Ptr<cv::Tracker> tracker_;
  bool started_ = false;
};

}  // namespace gazelab
