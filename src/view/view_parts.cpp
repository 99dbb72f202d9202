#include "view_parts.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gazelab::view {

std::string Shared::status() const {
  if (finished) return "finished";
  if (paused) return "paused";
  if (speed <= 0) return "running as fast as it goes";
  char s[64];
  std::snprintf(s, sizeof(s), "running at %gx real time", speed);
  return s;
}

double slower(double speed) { return speed <= 0 ? 1.0 : std::max(1.0 / 64, speed / 2); }
double faster(double speed) { return speed <= 0 ? 0.0 : std::min(16.0, speed * 2); }

cv::Mat latest(Shared& shared) {
  std::lock_guard lock(shared.mutex);
  return shared.picture;
}

void connect_live(Window& window, Shared& shared, const cv::Rect& scene) {
  window.on_key = [&window, &shared](int key, bool) {
    std::lock_guard lock(shared.mutex);
    switch (key) {
      case GLFW_KEY_SPACE:
        shared.paused = !shared.paused;
        break;
      case GLFW_KEY_RIGHT:
        shared.paused = true;
        ++shared.steps;
        break;
      case GLFW_KEY_MINUS:
        shared.speed = slower(shared.speed);
        break;
      case GLFW_KEY_EQUAL:
        shared.speed = faster(shared.speed);
        break;
      case GLFW_KEY_0:
        shared.speed = 0.0;
        break;
      case GLFW_KEY_1:
        shared.speed = 1.0;
        break;
      case GLFW_KEY_BACKSPACE:
        shared.reset = true;
        break;
      case GLFW_KEY_M:
        shared.maps = !shared.maps;
        break;
      case GLFW_KEY_H:
      case GLFW_KEY_F1:
        shared.help = !shared.help;
        break;
      case GLFW_KEY_ESCAPE:
        window.close();
        break;
      default:
        return;
    }
    shared.reanchor = shared.redraw = true;
    shared.changed.notify_all();
  };
  auto move = [&shared](CameraMove how, double dx, double dy) {
    std::lock_guard lock(shared.mutex);
    shared.moves.push_back({how, dx, dy});
    shared.redraw = true;
    shared.changed.notify_all();
  };
  window.on_drag = [scene, move](int button, bool shift, cv::Point2d start, cv::Point2d, cv::Point2d step) {
    if (!scene.contains(cv::Point(static_cast<int>(start.x), static_cast<int>(start.y)))) return;
    const double dx = step.x / scene.height, dy = step.y / scene.height;
    if (button == 0) move(shift ? CameraMove::rotate_horizontal : CameraMove::rotate_vertical, dx, dy);
    if (button == 1) move(shift ? CameraMove::pan_horizontal : CameraMove::pan_vertical, dx, dy);
    if (button == 2) move(CameraMove::zoom, dx, dy);
  };
  window.on_scroll = [scene, move](cv::Point2d at, double scroll) {
    if (scene.contains(cv::Point(static_cast<int>(at.x), static_cast<int>(at.y))))
      move(CameraMove::zoom, 0.0, -0.05 * scroll);
  };
}

void History::add(double t, const Values& gaze, const Values& joints) {
  auto put = [&](std::vector<PlotLine>& lines, const Values& values) {
    if (lines.empty())
      for (const auto& [name, v] : values) lines.push_back({name, {}, {}});
    for (size_t i = 0; i < lines.size() && i < values.size(); ++i) {
      lines[i].x.push_back(static_cast<float>(t));
      lines[i].y.push_back(static_cast<float>(values[i].second));
    }
  };
  t_.push_back(static_cast<float>(t));
  put(gaze_, gaze);
  put(joints_, joints);
}

Plot History::window(const std::vector<PlotLine>& lines, const std::string& title, double seconds) const {
  Plot plot{.title = title, .xlabel = "time (s)", .lines = {}, .cursor = {}};
  const size_t from =
      t_.empty() || !std::isfinite(seconds)
          ? 0
          : std::lower_bound(t_.begin(), t_.end(), static_cast<float>(t_.back() - seconds)) - t_.begin();
  for (const auto& line : lines)
    plot.lines.push_back({line.name, std::vector<float>(line.x.begin() + std::min(from, line.x.size()), line.x.end()),
                          std::vector<float>(line.y.begin() + std::min(from, line.y.size()), line.y.end())});
  return plot;
}

Plot History::gaze(const std::string& title, double seconds) const { return window(gaze_, title, seconds); }
Plot History::joints(const std::string& title, double seconds) const { return window(joints_, title, seconds); }

std::vector<std::tuple<cv::Rect, std::string, cv::Mat>> grid(
    const cv::Rect& area, const std::vector<std::pair<std::string, cv::Mat>>& pictures) {
  std::vector<std::tuple<cv::Rect, std::string, cv::Mat>> out;
  const int n = static_cast<int>(pictures.size());
  if (n == 0 || area.width <= 0 || area.height <= 0) return out;
  // As many columns as make the tiles largest for the first picture's shape.
  const cv::Size shape = pictures.front().second.empty() ? cv::Size(4, 3) : pictures.front().second.size();
  int cols = 1;
  double best = 0.0;
  for (int c = 1; c <= n; ++c) {
    const int r = (n + c - 1) / c;
    const double scale = std::min(static_cast<double>(area.width) / c / shape.width,
                                  static_cast<double>(area.height) / r / shape.height);
    if (scale > best) best = scale, cols = c;
  }
  const int rows = (n + cols - 1) / cols;
  for (int i = 0; i < n; ++i) {
    const int r = i / cols, c = i % cols;
    const int x0 = area.x + c * area.width / cols, x1 = area.x + (c + 1) * area.width / cols;
    const int y0 = area.y + r * area.height / rows, y1 = area.y + (r + 1) * area.height / rows;
    out.emplace_back(cv::Rect(x0, y0, x1 - x0, y1 - y0), pictures[i].first, pictures[i].second);
  }
  return out;
}

}  // namespace gazelab::view
