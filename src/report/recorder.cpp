#include "gazelab/report/recorder.hpp"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "gazelab/core/units.hpp"

namespace gazelab {
namespace {

void append(std::string& line, double v, const char* format) {
  line += ',';
  if (std::isnan(v)) {
    line += "nan";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, format, v);
  line += buf;
}

void append_point(std::string& line, const std::optional<Eigen::Vector2d>& p) {
  const double nan = std::nan("");
  append(line, p ? p->x() : nan, "%.3f");
  append(line, p ? p->y() : nan, "%.3f");
}

}  // namespace

Recorder::Recorder(const std::filesystem::path& dir, std::vector<JointName> roles, std::vector<std::string> cameras,
                   double fps, bool video, std::vector<std::string> extra)
    : dir_(dir), roles_(std::move(roles)), cameras_(cameras.size()), extra_(extra.size()), fps_(fps), video_(video) {
  csv_ = std::fopen((dir_ / "log.csv").c_str(), "w");
  if (!csv_) throw std::runtime_error("cannot write " + (dir_ / "log.csv").string());
  std::vector<std::string> columns{"t"};
  for (const JointName& r : roles_) {
    columns.push_back(r + "_cmd");
    columns.push_back(r + "_pos");
  }
  for (const auto& c : cameras)
    for (const char* suffix : {"_truth_x", "_truth_y", "_est_x", "_est_y"}) columns.push_back(c + suffix);
  columns.insert(columns.end(), extra.begin(), extra.end());
  std::string header;
  for (const auto& c : columns) header.append(header.empty() ? "" : ",").append(c);
  std::fprintf(csv_, "%s\n", header.c_str());
}

Recorder::~Recorder() {
  encoder_.reset();  // what is queued is encoded before the writer closes
  if (csv_) std::fclose(csv_);
}

void Recorder::write(const LogRow& row) {
  char t[32];
  std::snprintf(t, sizeof t, "%.4f", row.t);
  line_ = t;
  for (size_t i = 0; i < roles_.size(); ++i) {
    append(line_, rad2deg(row.command[i]), "%.4f");
    append(line_, rad2deg(row.position[i]), "%.4f");
  }
  for (size_t c = 0; c < cameras_; ++c) {
    append_point(line_, row.truth[c]);
    append_point(line_, row.estimate[c]);
  }
  for (size_t e = 0; e < extra_; ++e) append(line_, e < row.extra.size() ? row.extra[e] : std::nan(""), "%.4f");
  line_ += '\n';
  std::fputs(line_.c_str(), csv_);
}

cv::Mat marked(const Frame& frame, const Target* estimate) {
  cv::Mat tile = frame.image.clone();
  // Markers scale with the image so they read at 160x120 and at 640x480.
  const int size = std::max(5, tile.cols / 20);
  const auto& K = frame.K;
  cv::drawMarker(tile, cv::Point(cvRound(K.cx), cvRound(K.cy)), {255, 0, 0}, cv::MARKER_CROSS, size, 1);
  if (frame.truth && frame.truth->in_view) {
    const auto& p = frame.truth->pixel;
    cv::drawMarker(tile, cv::Point(cvRound(p.x()), cvRound(p.y())), {0, 200, 0}, cv::MARKER_CROSS, size, 1);
  }
  if (estimate && estimate->valid) {
    const auto& p = estimate->pixel;
    cv::drawMarker(tile, cv::Point(cvRound(p.x()), cvRound(p.y())), {0, 0, 255}, cv::MARKER_TILTED_CROSS, size, 1);
  }
  return tile;
}

namespace {
void label(cv::Mat& image, const std::string& text, cv::Point at) {
  const double scale = image.cols >= 480 ? 1.2 : 0.6;  // plain font: about 7 px tall on 160x120
  cv::putText(image, text, at, cv::FONT_HERSHEY_PLAIN, scale, cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_PLAIN, scale, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}
}  // namespace

void Recorder::video_frame(const std::vector<Frame>& frames, const std::vector<Target>& estimates) {
  if (!video_ || frames.empty()) return;
  if (!encoder_) encoder_ = std::make_unique<OrderedWorker>();
  // Every frame's image is new and never written after (cameras allocate each one), so the job shares them.
  encoder_->post([this, frames, estimates]() {
    try {
      encode(frames, estimates);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("writing video.avi failed: ") + e.what());
    }
  });
}

void Recorder::encode(const std::vector<Frame>& frames, const std::vector<Target>& estimates) {
  std::vector<cv::Mat> tiles;
  for (size_t i = 0; i < frames.size(); ++i) {
    tiles.push_back(marked(frames[i], i < estimates.size() ? &estimates[i] : nullptr));
    // Each tile says which camera it is, and the first one the time: white on a dark outline, small enough for
    // 160x120.
    label(tiles.back(), frames[i].camera, {2, 9});
    if (i == 0) {
      char t[32];
      std::snprintf(t, sizeof t, "t %.2f s", frames[i].t);
      label(tiles.back(), t, {2, tiles.back().rows - 3});
    }
  }
  cv::Mat side;
  cv::hconcat(tiles, side);
  if (!writer_) {
    const auto file = (dir_ / "video.avi").string();
    writer_ =
        std::make_unique<cv::VideoWriter>(file, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps_, side.size(), true);
    if (!writer_->isOpened()) throw std::runtime_error("cannot write " + file);
    // JPEG quality 80 instead of OpenCV's 95: a third less encoding time, and the markers stay crisp.
    writer_->set(cv::VIDEOWRITER_PROP_QUALITY, 80);
  }
  writer_->write(side);
}

void Recorder::finish() {
  if (encoder_) encoder_->finish();  // (its failures name video.avi)
  if (writer_) writer_->release();
  if (csv_) {
    const bool bad = std::ferror(csv_) != 0;
    const bool closed = std::fclose(csv_) == 0;
    csv_ = nullptr;
    if (bad || !closed) throw std::runtime_error("writing " + (dir_ / "log.csv").string() + " failed");
  }
}

}  // namespace gazelab
