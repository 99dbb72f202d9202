#include "window.hpp"

#define GLFW_INCLUDE_NONE
#include <GL/gl.h>
#include <GLFW/glfw3.h>

#include <opencv2/imgproc.hpp>

#include "gazelab/view/viewer.hpp"

namespace gazelab::view {
namespace {

std::string glfw_error;  // the last thing GLFW complained about, for NoDisplay's line

Window* self(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }

}  // namespace

Window::Window(const std::string& title, int width, int height) : picture_w_(width), picture_h_(height) {
  glfwSetErrorCallback([](int, const char* what) { glfw_error = what ? what : ""; });
  if (!glfwInit())
    throw NoDisplay("no display to open a window on (" + glfw_error + "): run view under X, or under xvfb-run");
  glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw NoDisplay("cannot open a window (" + glfw_error + ")");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // the picture comes at the loop's pace, not the screen's
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
    Window* me = self(w);
    if ((action == GLFW_PRESS || action == GLFW_REPEAT) && me->on_key) me->on_key(key, mods & GLFW_MOD_SHIFT);
  });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
    Window* me = self(w);
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    if (action == GLFW_PRESS) {
      me->button_ = button <= 2 ? button : -1;
      me->press_ = me->last_ = me->to_picture(x, y);
      if (me->on_press && me->button_ >= 0) me->on_press(me->button_, me->press_);
    } else {
      me->button_ = -1;
    }
  });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
    Window* me = self(w);
    if (me->button_ < 0) return;
    const cv::Point2d now = me->to_picture(x, y);
    const bool shift =
        glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    if (me->on_drag) me->on_drag(me->button_, shift, me->press_, now, now - me->last_);
    me->last_ = now;
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
    Window* me = self(w);
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    if (me->on_scroll) me->on_scroll(me->to_picture(x, y), dy);
  });
  show(cv::Mat());
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::closing() const { return glfwWindowShouldClose(window_); }

void Window::close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

void Window::title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void Window::wait(double seconds) { glfwWaitEventsTimeout(seconds); }

cv::Point2d Window::to_picture(double x, double y) const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  return {w > 0 ? x * picture_w_ / w : x, h > 0 ? y * picture_h_ / h : y};
}

void Window::show(const cv::Mat& picture, cv::Mat* contents) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  glViewport(0, 0, w, h);
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (!picture.empty() && w > 0 && h > 0) {
    cv::Mat rgb;
    cv::cvtColor(picture, rgb, cv::COLOR_BGR2RGB);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // From the top-left corner downwards: the picture's rows run top-down, GL's bottom-up.
    glRasterPos2f(-1.0f, 1.0f);
    glPixelZoom(static_cast<float>(w) / rgb.cols, -static_cast<float>(h) / rgb.rows);
    glDrawPixels(rgb.cols, rgb.rows, GL_RGB, GL_UNSIGNED_BYTE, rgb.data);
  }
  if (contents) {  // read back before the swap: after it the back buffer's contents are undefined
    cv::Mat rgb(h, w, CV_8UC3), flipped;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data);
    cv::flip(rgb, flipped, 0);
    cv::cvtColor(flipped, *contents, cv::COLOR_RGB2BGR);
  }
  glfwSwapBuffers(window_);
}

}  // namespace gazelab::view
