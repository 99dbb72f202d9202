#include "gazelab/hw/video_cameras.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "gazelab/core/error.hpp"

namespace gazelab {

VideoCameras::VideoCameras(const std::vector<std::string>& sources, std::vector<std::string> names, bool devices,
                           int width, int height, double fps, double fovy)
    : sources_(sources),
      names_(std::move(names)),
      devices_(devices),
      width_(width),
      height_(height),
      fps_(fps),
      K_(Intrinsics::from_fovy(width, height, fovy)),
      start_(std::chrono::steady_clock::now()) {
  if (sources.empty() || sources.size() > names_.size())
    throw std::invalid_argument("one source per camera, at most " + std::to_string(names_.size()));
  names_.resize(sources.size());
  for (const auto& src : sources) {
    auto cap = std::make_unique<cv::VideoCapture>();
    const bool ok = devices ? cap->open(src, cv::CAP_V4L2) : cap->open(src);
    if (!ok || !cap->isOpened())
      throw ConfigError(src, 0, "", devices ? "cannot open the camera" : "cannot open the video");
    if (devices) {
      cap->set(cv::CAP_PROP_FRAME_WIDTH, width);
      cap->set(cv::CAP_PROP_FRAME_HEIGHT, height);
      cap->set(cv::CAP_PROP_FPS, fps);
    }
    captures_.push_back(std::move(cap));
  }
}

VideoCameras::~VideoCameras() = default;

std::vector<std::string> VideoCameras::names() const { return names_; }

std::vector<Frame> VideoCameras::grab(double) {
  std::vector<Frame> frames;
  const auto names = this->names();
  for (size_t i = 0; i < captures_.size(); ++i) {
    cv::Mat image;
    if (!captures_[i]->read(image) || image.empty()) {
      if (devices_) throw std::runtime_error(sources_[i] + ": the camera stopped delivering frames");
      return {};  // the file has ended
    }
    Frame f;
    f.camera = names[i];
    f.K = K_;
    if (image.size() != cv::Size(width_, height_))
      cv::resize(image, image, cv::Size(width_, height_), 0, 0, cv::INTER_AREA);
    if (image.channels() == 1) cv::cvtColor(image, image, cv::COLOR_GRAY2BGR);
    f.image = image;
    const double pos = captures_[i]->get(cv::CAP_PROP_POS_MSEC);
    f.t = devices_ ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()
                   : (pos > 0 ? pos / 1000.0 : static_cast<double>(frame_) / fps_);
    frames.push_back(std::move(f));
  }
  ++frame_;
  return frames;
}

}  // namespace gazelab
