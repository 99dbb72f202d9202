#pragma once
// One GLFW window that shows a picture drawn elsewhere and reports keys and mouse drags in the picture's pixels.

#include <functional>
#include <opencv2/core.hpp>
#include <string>

struct GLFWwindow;

namespace gazelab::view {

class Window {
 public:
  // Throws NoDisplay, in one line, when no window can be opened.
  Window(const std::string& title, int width, int height);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  bool closing() const;
  void close();
  void title(const std::string& title);
  // Handles the events that came (waiting at most seconds for one).
  void wait(double seconds);
  // Draws the picture (BGR, scaled to the window) and shows it; contents: what the window then shows, read back
  // from it (BGR, top row first, the window's size).
  void show(const cv::Mat& picture, cv::Mat* contents = nullptr);

  // Input, in the picture's pixels (origin top left). key: a GLFW key code; shift: whether Shift was held.
  std::function<void(int key, bool shift)> on_key;
  // A drag with a button held (0 left, 1 right, 2 middle): where it started, where it is, and its last step.
  std::function<void(int button, bool shift, cv::Point2d start, cv::Point2d now, cv::Point2d step)> on_drag;
  std::function<void(int button, cv::Point2d at)> on_press;
  std::function<void(cv::Point2d at, double scroll)> on_scroll;

 private:
  cv::Point2d to_picture(double x, double y) const;
  GLFWwindow* window_ = nullptr;
  int picture_w_ = 0, picture_h_ = 0;
  int button_ = -1;
  cv::Point2d press_, last_;
};

}  // namespace gazelab::view
