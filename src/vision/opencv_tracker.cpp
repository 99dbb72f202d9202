#include "gazelab/vision/opencv_tracker.hpp"

#include <opencv2/tracking.hpp>
#include <opencv2/video/tracking.hpp>
#include <stdexcept>

namespace gazelab {

bool OpenCvTracker::known(const std::string& kind) { return kind == "csrt" || kind == "kcf" || kind == "mil"; }

OpenCvTracker::OpenCvTracker(const std::string& kind) : kind_(kind) {
  if (!known(kind)) throw std::invalid_argument("unknown OpenCV tracker '" + kind + "' (csrt, kcf, mil)");
}

OpenCvTracker::~OpenCvTracker() = default;

Target OpenCvTracker::track(const Frame& frame) {
  Target target;
  if (!started_) {
    if (!frame.truth || !frame.truth->in_view) return target;
    // The ground-truth box: the target's apparent disc, at least 8 px across.
    const double r = std::max(4.0, frame.truth->radius_px);
    const cv::Rect box(cvRound(frame.truth->pixel.x() - r), cvRound(frame.truth->pixel.y() - r), cvRound(2 * r),
                       cvRound(2 * r));
    if (kind_ == "csrt")
      tracker_ = cv::TrackerCSRT::create();
    else if (kind_ == "kcf")
      tracker_ = cv::TrackerKCF::create();
    else
      tracker_ = cv::TrackerMIL::create();
    tracker_->init(frame.image, box & cv::Rect(0, 0, frame.image.cols, frame.image.rows));
    started_ = true;
    target.valid = true;
    target.pixel = frame.truth->pixel;
    target.confidence = 1.0;
    return target;
  }
  cv::Rect box;
  if (tracker_->update(frame.image, box)) {
    target.valid = true;
    // Box centre in pixel-centre coordinates: a box [x, x + w) spans pixel centres x .. x + w - 1.
    target.pixel = {box.x + 0.5 * (box.width - 1), box.y + 0.5 * (box.height - 1)};
    target.confidence = 1.0;
  }
  return target;
}

}  // namespace gazelab
