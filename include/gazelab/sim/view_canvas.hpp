#pragma once
// The viewer's picture, drawn off-screen by MuJoCo's renderer: the world from a free camera, images, line plots
// and text, read back as one image that the window shows and a screenshot saves.

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/sim/world.hpp"

namespace gazelab {

struct PlotLine {
  std::string name;
  std::vector<float> x, y;
};

struct Plot {
  std::string title;
  std::string xlabel;
  std::vector<PlotLine> lines;
  std::optional<double> cursor;  // a vertical line at this x (playback's present time)
};

enum class Corner { top_left, top_right, bottom_left, bottom_right };

// How a mouse drag turns the free camera, as in MuJoCo's simulate.
enum class CameraMove { rotate_vertical, rotate_horizontal, pan_vertical, pan_horizontal, zoom };

class ViewCanvas {
 public:
  // With a world: its scene can be drawn, in the world's renderer's context (current on this thread, as the
  // simulated cameras leave it). Without one (a finished run): a context of the canvas's own.
  ViewCanvas(World* world, int width, int height);
  ~ViewCanvas();
  ViewCanvas(const ViewCanvas&) = delete;
  ViewCanvas& operator=(const ViewCanvas&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Starts a picture: the canvas's own buffer, cleared to dark grey.
  void begin();
  // The world from the free camera into r (pixels, origin top left). Needs a world.
  void scene(const cv::Rect& r);
  // Points the free camera at the space between eye and target (world points, metres), from behind the eye and
  // to one side, above: the head, its target and what lies between in one view.
  void frame_view(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);
  // dx, dy: the drag as fractions of the scene's height.
  void move_camera(CameraMove how, double dx, double dy);
  // A BGR (or one-channel) image scaled into r, its aspect kept; returns where it went.
  cv::Rect image(const cv::Rect& r, const cv::Mat& image);
  void plot(const cv::Rect& r, const Plot& plot);
  // Text in a corner of r: a column of titles and one of values, lines split at '\n'.
  void text(const cv::Rect& r, const std::string& titles, const std::string& values = "",
            Corner corner = Corner::top_left);
  // A bar across r filled to fraction (0..1): playback's time slider.
  void bar(const cv::Rect& r, double fraction);
  // The picture as drawn so far: BGR, top row first.
  cv::Mat read();

 private:
  struct Gl;
  World* world_;
  int width_;
  int height_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace gazelab
