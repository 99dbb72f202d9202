// gazelab view RUN_DIR: a finished run's video with its log's plots in step and a time slider.

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <csv.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <thread>

#include "gazelab/core/error.hpp"
#include "gazelab/view/viewer.hpp"
#include "view_parts.hpp"

namespace gazelab {

PlaybackLayout playback_layout(int width, int height) {
  constexpr int kSlider = 28;
  const int video_h = height * 3 / 5, plots_h = height - video_h - kSlider;
  return {.video = {0, 0, width, video_h},
          .gaze_plot = {0, video_h, width / 2, plots_h},
          .joint_plot = {width / 2, video_h, width - width / 2, plots_h},
          .slider = {0, height - kSlider, width, kSlider}};
}

namespace {

namespace fs = std::filesystem;

// A run's log.csv by libcsv: the header's names and every row's numbers (an empty field or "nan" is NaN).
struct RunLog {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
};

RunLog read_log(const fs::path& file) {
  struct Reader {
    const fs::path& file;
    RunLog log;
    std::vector<double> row;
    size_t line = 1;
    std::string error;
  } r{file, {}, {}, 1, {}};
  auto field = [](void* text, size_t len, void* data) {
    auto& r = *static_cast<Reader*>(data);
    const std::string s(static_cast<const char*>(text), len);
    if (r.line == 1) {
      r.log.names.push_back(s);
      return;
    }
    char* end = nullptr;
    const double v = s.empty() ? std::nan("") : std::strtod(s.c_str(), &end);
    if (!s.empty() && end != s.c_str() + s.size() && r.error.empty()) {
      const size_t col = r.row.size();
      r.error = "column " + (col < r.log.names.size() ? r.log.names[col] : std::to_string(col + 1)) +
                ": not a number: '" + s + "' (line " + std::to_string(r.line) + ")";
    }
    r.row.push_back(v);
  };
  auto end_row = [](int, void* data) {
    auto& r = *static_cast<Reader*>(data);
    if (r.line > 1) {
      if (r.row.size() != r.log.names.size() && r.error.empty())
        r.error = "line " + std::to_string(r.line) + " has " + std::to_string(r.row.size()) +
                  " fields where the header has " + std::to_string(r.log.names.size());
      r.log.rows.push_back(std::move(r.row));
    }
    r.row.clear();
    ++r.line;
  };
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string(), 0, "", "cannot read it");
  csv_parser parser;
  if (csv_init(&parser, CSV_APPEND_NULL) != 0) throw std::runtime_error("libcsv: cannot start a parser");
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof(buffer));
    const size_t n = static_cast<size_t>(in.gcount());
    if (csv_parse(&parser, buffer, n, field, end_row, &r) != n) {
      const std::string why = csv_strerror(csv_error(&parser));
      csv_free(&parser);
      throw ConfigError(file.string(), static_cast<int>(r.line), "", why);
    }
  }
  csv_fini(&parser, field, end_row, &r);
  csv_free(&parser);
  if (!r.error.empty()) throw ConfigError(file.string(), 0, "", r.error);
  if (r.log.names.empty() || r.log.names[0] != "t") throw ConfigError(file.string(), 1, "t", "not a run's log");
  return r.log;
}

// The log's rows as the plots' history: *_gaze_err_deg columns and each joint's *_pos (both in degrees there).
view::History history_of(const RunLog& log) {
  std::vector<std::pair<size_t, std::string>> gaze, joints;
  for (size_t i = 0; i < log.names.size(); ++i) {
    const std::string& n = log.names[i];
    if (n.ends_with(view::kGazeColumn)) gaze.emplace_back(i, n.substr(0, n.size() - view::kGazeColumn.size()));
    if (n.ends_with(view::kPositionColumn))
      joints.emplace_back(i, n.substr(0, n.size() - view::kPositionColumn.size()));
  }
  view::History h;
  for (const auto& row : log.rows) {
    view::History::Values g, j;
    for (const auto& [i, name] : gaze) g.emplace_back(name, row[i]);
    for (const auto& [i, name] : joints) j.emplace_back(name, row[i]);
    h.add(row[0], g, j);
  }
  return h;
}

// What the window asks of the composer and what it gets back.
struct Playback {
  std::mutex mutex;
  std::condition_variable changed;
  long wanted = 0;    // the frame to show
  long drawn = -1;    // the frame the picture holds
  long pictures = 0;  // pictures composed so far
  cv::Mat picture;
  std::string status;
  bool quit = false;
  std::string error;
};

}  // namespace

int view_run(const fs::path& run_dir, const ViewOptions& o) {
  for (const char* needed : {"log.csv", "video.avi"})
    if (!fs::is_regular_file(run_dir / needed))
      throw ConfigError(run_dir.string(), 0, "",
                        std::string("not a run folder to play: ") + needed + " is missing" +
                            (std::string(needed) == "video.avi" ? " (the run had record.video: false)" : ""));
  const RunLog log = read_log(run_dir / "log.csv");
  const view::History history = history_of(log);
  cv::VideoCapture probe((run_dir / "video.avi").string());
  if (!probe.isOpened()) throw ConfigError((run_dir / "video.avi").string(), 0, "", "OpenCV cannot read this video");
  const long frames = std::min<long>(static_cast<long>(probe.get(cv::CAP_PROP_FRAME_COUNT)), log.rows.size());
  const double fps = probe.get(cv::CAP_PROP_FPS) > 0 ? probe.get(cv::CAP_PROP_FPS) : 30.0;
  probe.release();
  if (frames <= 0) throw ConfigError(run_dir.string(), 0, "", "the run has no frames to play");

  view::Window window("gazelab view: " + run_dir.filename().string(), o.width, o.height);
  const PlaybackLayout layout = playback_layout(o.width, o.height);
  Playback pb;

  // The composer draws on its own thread: the canvas's EGL context cannot be current beside the window's.
  std::thread composer([&] {
    try {
      ViewCanvas canvas(nullptr, o.width, o.height);
      cv::VideoCapture video((run_dir / "video.avi").string());
      long next = 0;  // the frame the capture reads next
      cv::Mat image;
      // The whole run's plots, built once: only their cursor moves from picture to picture.
      Plot gaze = history.gaze("gaze error (deg)"), joints = history.joints("joint position (deg)");
      while (true) {
        long k = 0;
        std::string status;
        {
          std::unique_lock lock(pb.mutex);
          pb.changed.wait(lock, [&] { return pb.quit || pb.wanted != pb.drawn; });
          if (pb.quit) return;
          k = pb.wanted;
          status = pb.status;
        }
        if (k != next) video.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(k));
        if (!video.read(image)) throw std::runtime_error("video.avi: cannot read frame " + std::to_string(k));
        next = k + 1;
        const double t = log.rows[k][0];
        canvas.begin();
        canvas.image(layout.video, image);
        gaze.cursor = joints.cursor = t;
        canvas.plot(layout.gaze_plot, gaze);
        canvas.plot(layout.joint_plot, joints);
        canvas.bar(layout.slider, frames > 1 ? static_cast<double>(k) / (frames - 1) : 1.0);
        char values[512];
        std::snprintf(values, sizeof(values), "%.2f / %.2f s\n%ld / %ld\n%s\n%s", t, log.rows[frames - 1][0], k,
                      frames - 1, status.c_str(), run_dir.c_str());
        canvas.text(layout.video, "time\nframe\nstate\nrun folder", values);
        canvas.text(layout.video, view::kPlaybackHelp, "", Corner::bottom_left);
        cv::Mat picture = canvas.read();
        std::lock_guard lock(pb.mutex);
        pb.picture = std::move(picture);
        pb.drawn = k;
        ++pb.pictures;
      }
    } catch (const std::exception& e) {
      std::lock_guard lock(pb.mutex);
      pb.error = e.what();
      pb.quit = true;
    }
  });

  // The window's side: where in the run it is, and how fast it moves on.
  double position = 0.0;  // frames, fractional while playing
  bool playing = true;
  double speed = o.frames >= 0 ? 0.0 : 1.0;  // 0: one frame per picture, as fast as it goes (what tests use)
  auto seek = [&](cv::Point2d at) {
    if (!layout.slider.contains(cv::Point(static_cast<int>(at.x), static_cast<int>(at.y)))) return;
    position = std::clamp((at.x - layout.slider.x) / std::max(1, layout.slider.width - 1), 0.0, 1.0) * (frames - 1);
    playing = false;
  };
  window.on_press = [&](int button, cv::Point2d at) {
    if (button == 0) seek(at);
  };
  window.on_drag = [&](int button, bool, cv::Point2d start, cv::Point2d now, cv::Point2d) {
    if (button == 0 && layout.slider.contains(cv::Point(static_cast<int>(start.x), static_cast<int>(start.y))))
      seek({now.x, static_cast<double>(layout.slider.y)});
  };
  window.on_key = [&](int key, bool) {
    switch (key) {
      case GLFW_KEY_SPACE:
        playing = !playing;
        if (playing && position >= frames - 1) position = 0;
        break;
      case GLFW_KEY_RIGHT:
        playing = false;
        position = std::min<double>(frames - 1, std::floor(position) + 1);
        break;
      case GLFW_KEY_LEFT:
        playing = false;
        position = std::max(0.0, std::floor(position) - 1);
        break;
      case GLFW_KEY_HOME:
        position = 0;
        break;
      case GLFW_KEY_END:
        position = frames - 1;
        break;
      case GLFW_KEY_MINUS:
        speed = view::slower(speed);
        break;
      case GLFW_KEY_EQUAL:
        speed = view::faster(speed);
        break;
      case GLFW_KEY_ESCAPE:
        window.close();
        break;
      default:
        break;
    }
  };

  using Clock = std::chrono::steady_clock;
  auto last_tick = Clock::now();
  long last_pictures = 0;
  cv::Mat saved;
  bool failed = false;
  const std::string name = "gazelab view: " + run_dir.filename().string();
  std::string title, shown;
  while (true) {
    window.wait(0.01);
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last_tick).count();
    last_tick = now;
    cv::Mat picture;
    long pictures = 0;
    {
      std::lock_guard lock(pb.mutex);
      failed = !pb.error.empty();
      pictures = pb.pictures;
      if (pictures > last_pictures) picture = pb.picture;
      if (playing) {
        if (speed > 0)
          position = std::min<double>(frames - 1, position + dt * fps * speed);
        else if (pictures > last_pictures && pb.drawn == static_cast<long>(position))
          position = std::min<double>(frames - 1, position + 1);
        if (position >= frames - 1 && speed > 0) playing = false;
      }
      pb.wanted = static_cast<long>(position);
      char status[64];
      std::snprintf(status, sizeof(status), "playing at %gx", speed);
      pb.status = playing ? (speed > 0 ? status : "playing every frame") : "paused";
      // The window's title, as the live view's: the frame shown and the state (what a script can read).
      shown = name + " | frame " + std::to_string(std::max(pb.drawn, 0L)) + " / " + std::to_string(frames - 1) + " | " +
              pb.status;
    }
    if (shown != title) window.title(title = shown);
    pb.changed.notify_all();
    const bool last = o.frames >= 0 && (pictures >= o.frames || (pictures > 0 && pb.drawn >= frames - 1));
    if (picture.empty() && last) {
      std::lock_guard lock(pb.mutex);
      picture = pb.picture;
    }
    if (!picture.empty() || last) {
      window.show(picture, last ? &saved : nullptr);
      last_pictures = pictures;
    }
    if (failed || last || window.closing() || (o.interrupt && o.interrupt->load())) break;
  }
  {
    std::lock_guard lock(pb.mutex);
    pb.quit = true;
  }
  pb.changed.notify_all();
  composer.join();
  if (!pb.error.empty()) throw std::runtime_error(pb.error);
  if (!o.screenshot.empty()) {
    if (saved.empty()) window.show(pb.picture, &saved);  // (the composer has ended)
    if (!cv::imwrite(o.screenshot.string(), saved))
      throw std::runtime_error("cannot write the screenshot " + o.screenshot.string());
    std::printf("screenshot: %s\n", o.screenshot.c_str());
  }
  return o.interrupt && o.interrupt->load() ? 130 : 0;
}

}  // namespace gazelab
