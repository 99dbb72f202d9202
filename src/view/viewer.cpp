#include "gazelab/view/viewer.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "gazelab/core/units.hpp"
#include "gazelab/loop/runner.hpp"
#include "gazelab/report/recorder.hpp"
#include "gazelab/sim/view_canvas.hpp"
#include "gazelab/vision/tracker.hpp"
#include "view_parts.hpp"
#include "window.hpp"

namespace gazelab {

ViewLayout live_layout(int width, int height, size_t cameras) {
  ViewLayout l;
  const int left = width * 3 / 5, scene_h = height * 5 / 8;
  l.scene = {0, 0, left, scene_h};
  l.gaze_plot = {0, scene_h, left / 2, height - scene_h};
  l.joint_plot = {left / 2, scene_h, left - left / 2, height - scene_h};
  const int n = static_cast<int>(std::max<size_t>(cameras, 1));
  for (int c = 0; c < n && c < static_cast<int>(cameras); ++c)
    l.cameras.emplace_back(left, c * height / n, width - left, (c + 1) * height / n - c * height / n);
  return l;
}

namespace {

using Clock = std::chrono::steady_clock;
using view::Shared;

constexpr double kPlotSeconds = 10.0;  // the live plots show the last this many seconds

// One run in the window: the loop's frames drawn as they come, its pace set by the window's controls.
class LiveRun {
 public:
  LiveRun(const Scenario& s, const ViewOptions& o, Shared& shared, std::atomic<bool>& stop)
      : s_(s), o_(o), shared_(shared), stop_(stop) {}

  void frame(const FrameRecord& r) {
    if (!canvas_) {
      canvas_ = std::make_unique<ViewCanvas>(r.world, o_.width, o_.height);
      if (const size_t dom = s_.head.dominant_index(); r.world && dom < r.frames.size())
        frame_scene(*r.world, r.frames[dom]);
      layout_ = live_layout(o_.width, o_.height, r.frames.size());
      for (size_t i = 0; i < r.extra_names.size(); ++i)
        if (const auto& n = r.extra_names[i]; n.ends_with(view::kGazeColumn))
          gaze_columns_.emplace_back(i, n.substr(0, n.size() - view::kGazeColumn.size()));
    }
    ++frames_seen_;
    history_.add(r.row.t, gaze_values(r), joint_values(r));
    // On real cameras the loop runs on the wall clock and a head cannot wait: no pause, no pace but its own.
    const bool on_time = r.world && pace(r.row.t);
    // A picture costs more than a frame on a software renderer (about 50 ms at 1280x720 against 13 ms for the
    // uc9 loop): behind time, or as fast as it goes, the loop runs on and the window gets one every 40 ms.
    const bool last = o_.frames >= 0 && frames_seen_ >= o_.frames;
    drawn_ = false;
    if (on_time || last || Clock::now() - last_picture_ >= std::chrono::milliseconds(40)) publish(r);
    if (last) {
      stop_ = true;  // the picture the window saves stays the last one
      return;
    }
    if (r.world) hold(r);
  }
  void end() { canvas_.reset(); }  // before the world's renderer goes

 private:
  std::vector<std::pair<std::string, double>> gaze_values(const FrameRecord& r) const {
    std::vector<std::pair<std::string, double>> out;
    for (const auto& [i, name] : gaze_columns_)
      out.emplace_back(name, i < r.row.extra.size() ? r.row.extra[i] : std::nan(""));
    return out;
  }
  static std::vector<std::pair<std::string, double>> joint_values(const FrameRecord& r) {
    std::vector<std::pair<std::string, double>> out;
    for (size_t j = 0; j < r.roles.size() && j < r.row.position.size(); ++j)
      out.emplace_back(r.roles[j], rad2deg(r.row.position[j]));
    return out;
  }

  // The dominant camera and its target (or a metre ahead of it) in view.
  void frame_scene(const World& world, const Frame& frame) {
    const CameraPose pose = world.camera_pose(world.camera_id(frame.camera));
    const Eigen::Vector3d ahead = pose.position + pose.rotation.col(2);  // OpenCV axes: z looks forward
    canvas_->frame_view(pose.position, frame.truth && frame.truth->depth > 0 ? frame.truth->position : ahead);
  }

  // Real time times the speed, from the last anchor; a machine too slow for it runs as fast as it can. Returns
  // whether the loop is on time (it waited for this frame's moment, or the pace was just set).
  bool pace(double t) {
    std::unique_lock lock(shared_.mutex);
    if (shared_.speed <= 0 || shared_.reanchor || !anchored_) {
      anchor_wall_ = Clock::now();
      anchor_t_ = t;
      const bool set = shared_.reanchor || (!anchored_ && shared_.speed > 0);
      anchored_ = shared_.speed > 0;
      shared_.reanchor = false;
      return set;
    }
    const auto due = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>((t - anchor_t_) / shared_.speed));
    const auto now = Clock::now();
    if (now > due + std::chrono::milliseconds(250)) anchored_ = false;  // too far behind to catch up: start afresh
    if (now >= due) return false;
    shared_.changed.wait_until(lock, due, [&] { return shared_.quit || shared_.reset || shared_.reanchor; });
    return true;
  }

  cv::Mat compose(const FrameRecord& r, bool maps) {
    std::vector<view::Move> moves;
    std::string status;
    bool help = false;
    {
      std::lock_guard lock(shared_.mutex);
      moves.swap(shared_.moves);
      status = shared_.status();
      help = shared_.help || shared_.paused;
    }
    for (const auto& m : moves) canvas_->move_camera(m.how, m.dx, m.dy);
    ViewCanvas& c = *canvas_;
    c.begin();
    if (r.world)
      c.scene(layout_.scene);
    else
      c.text(layout_.scene, "no simulated world: the rig's cameras are real");
    if (maps)
      draw_maps(r);
    else
      for (size_t i = 0; i < layout_.cameras.size() && i < r.frames.size(); ++i) {
        c.image(layout_.cameras[i], marked(r.frames[i], i < r.targets.size() ? &r.targets[i] : nullptr));
        c.text(layout_.cameras[i], r.frames[i].camera);
      }
    c.plot(layout_.gaze_plot, history_.gaze("gaze error (deg)", kPlotSeconds));
    c.plot(layout_.joint_plot, history_.joints("joint position (deg)", kPlotSeconds));
    char values[512];
    std::snprintf(values, sizeof(values), "%.2f / %.2f s\n%ld\n%s\n%s", r.row.t, s_.duration, frames_seen_ - 1,
                  status.c_str(), folder_.c_str());
    c.text(layout_.scene, "time\nframe\nstate\nrun folder", values);
    char caption[512];
    std::snprintf(caption, sizeof(caption), "t %.3f s | frame %ld | %s | %s", r.row.t, frames_seen_ - 1, status.c_str(),
                  folder_.c_str());
    caption_ = caption;
    // Text is slow to draw on a software renderer (the two lines of keys cost 10 ms): the keys while paused or asked.
    c.text(layout_.scene, help ? view::kLiveHelp : "h: keys and mouse", "", Corner::bottom_left);
    return c.read();
  }

  // The dominant tracker's inner pictures in a grid over the camera panels, each labelled.
  void draw_maps(const FrameRecord& r) {
    cv::Rect area = layout_.cameras.empty() ? layout_.scene : layout_.cameras.front();
    for (const auto& p : layout_.cameras) area |= p;
    const auto maps = r.tracker ? r.tracker->maps() : std::vector<std::pair<std::string, cv::Mat>>{};
    if (maps.empty()) {
      canvas_->text(area, "this tracker has no inner pictures");
      return;
    }
    for (const auto& [rect, name, image] : view::grid(area, maps)) {
      canvas_->image(rect, image);
      canvas_->text(rect, name);
    }
  }

  void publish(const FrameRecord& r) {
    bool maps = false;
    {
      std::lock_guard lock(shared_.mutex);
      maps = shared_.maps;
      shared_.redraw = false;  // what asked for one is drawn now
    }
    cv::Mat picture = compose(r, maps);
    std::lock_guard lock(shared_.mutex);
    shared_.picture = std::move(picture);
    shared_.caption = caption_;
    ++shared_.published;
    drawn_ = true;
    last_picture_ = Clock::now();
  }

  // Paused: the loop waits here; a step lets one frame through; moving the camera or toggling the maps redraws.
  void hold(const FrameRecord& r) {
    std::unique_lock lock(shared_.mutex);
    while (shared_.paused && !shared_.quit && !shared_.reset) {
      if (shared_.steps > 0) {
        --shared_.steps;
        break;
      }
      if (shared_.redraw || !drawn_) {
        lock.unlock();
        publish(r);
        lock.lock();
        continue;
      }
      shared_.changed.wait(lock);
    }
    if (shared_.quit || shared_.reset) stop_ = true;
  }

 public:
  std::string folder_;

 private:
  const Scenario& s_;
  const ViewOptions& o_;
  Shared& shared_;
  std::atomic<bool>& stop_;
  std::unique_ptr<ViewCanvas> canvas_;
  ViewLayout layout_;
  std::vector<std::pair<size_t, std::string>> gaze_columns_;  // (extra column, camera's log prefix)
  view::History history_;
  Clock::time_point anchor_wall_;
  double anchor_t_ = 0.0;
  bool anchored_ = false;
  long frames_seen_ = 0;
  bool drawn_ = false;  // this frame's picture was composed
  Clock::time_point last_picture_;
  std::string caption_;
};

}  // namespace

int view_scenario(const Scenario& s, const Rig& rig, const ViewOptions& o) {
  view::Window window("gazelab view: " + s.name, o.width, o.height);
  Shared shared;
  shared.speed = o.frames >= 0 ? 0.0 : 1.0;  // a counted view (the tests') runs as fast as it can
  shared.maps = o.maps;
  const ViewLayout layout = live_layout(o.width, o.height, s.head.cameras.size());
  view::connect_live(window, shared, layout.scene);

  std::atomic<bool> stop{false};
  std::thread worker([&] {
    std::filesystem::path dir = o.out_dir;
    while (true) {
      LiveRun live(s, o, shared, stop);
      live.folder_ = dir.string();
      RunOptions ro;
      ro.out_dir = dir;
      ro.report = o.report;
      ro.interrupt = &stop;
      ro.on_frame = [&](const FrameRecord& r) { live.frame(r); };
      ro.on_end = [&] { live.end(); };
      std::string error;
      try {
        const RunSummary summary = run_scenario(s, rig, ro);
        std::printf("run folder: %s (%ld frames, %.2f s simulated%s)\n", dir.c_str(), summary.frames,
                    summary.sim_seconds, summary.note.empty() ? "" : (", " + summary.note).c_str());
      } catch (const std::exception& e) {
        error = e.what();
      }
      std::fflush(stdout);
      std::unique_lock lock(shared.mutex);
      if (!error.empty()) {
        shared.error = error;
        shared.finished = true;
        return;
      }
      // At its end the window stays, as simulate's does, until closed or reset (not a counted view: it exits).
      if (!shared.reset) {
        shared.finished = true;
        shared.changed.notify_all();
        if (o.frames >= 0) return;
        shared.changed.wait(lock, [&] { return shared.quit || shared.reset; });
      }
      if (shared.quit || !o.next_out_dir) return;
      shared.reset = shared.finished = false;
      shared.reanchor = true;
      stop = false;
      dir = o.next_out_dir();
    }
  });

  cv::Mat saved;
  long shown = 0;
  std::string title;  // the window's: the scenario, the frame shown, its state (what a script can read)
  while (true) {
    window.wait(0.02);
    cv::Mat picture;
    bool finished = false;
    long published = 0;
    std::string caption;
    {
      std::lock_guard lock(shared.mutex);
      if (shared.published > shown) picture = shared.picture;
      published = shared.published;
      finished = shared.finished;
      caption = shared.caption;
    }
    const bool last = o.frames >= 0 && (published >= o.frames || finished);
    if (!picture.empty() || last) {
      window.show(picture.empty() ? view::latest(shared) : picture, last ? &saved : nullptr);
      shown = published;
    }
    if (last || window.closing() || (o.interrupt && o.interrupt->load())) break;
    const std::string now = "gazelab view: " + s.name + (caption.empty() ? "" : " | " + caption) +
                            (finished ? " | finished: backspace runs it again" : "");
    if (now != title) window.title(title = now);
    std::lock_guard lock(shared.mutex);
    if (!shared.error.empty()) break;
  }
  {
    std::lock_guard lock(shared.mutex);
    shared.quit = true;
    stop = true;
  }
  shared.changed.notify_all();
  worker.join();
  if (!o.screenshot.empty()) {
    if (saved.empty()) window.show(view::latest(shared), &saved);
    if (!cv::imwrite(o.screenshot.string(), saved))
      throw std::runtime_error("cannot write the screenshot " + o.screenshot.string());
    std::printf("screenshot: %s\n", o.screenshot.c_str());
  }
  if (!shared.error.empty()) throw std::runtime_error(shared.error);
  return o.interrupt && o.interrupt->load() ? 130 : 0;
}

}  // namespace gazelab
