#pragma once
// The interactive viewer: a window on a scenario while it runs (the scene from a free camera, each camera's image
// with truth and estimate, live plots) or on a finished run (its video, log plots and a time slider).

#include <atomic>
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "gazelab/scenario/rig.hpp"
#include "gazelab/scenario/scenario.hpp"

namespace gazelab {

// No window can be opened (no display, or GLFW cannot reach it): one line that says so.
class NoDisplay : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ViewOptions {
  std::filesystem::path out_dir;                        // the run folder, as `run` writes it
  std::function<std::filesystem::path()> next_out_dir;  // a fresh folder for each reset (Backspace)
  bool report = true;                                   // build the report at a run's end, as `run` does
  long frames = -1;                  // >= 0: show this many frames (or up to the run's end), then exit
  std::filesystem::path screenshot;  // with frames: the window saved here (PNG) before exit
  bool maps = false;                 // start with the tracker's inner pictures in the camera panels (key m)
  int width = 1280;                  // the window's picture, pixels
  int height = 720;
  const std::atomic<bool>* interrupt = nullptr;  // Ctrl-C: the run ends as `run`'s would, and the window closes
};

// Where the live view puts each panel (pixels, origin top left), for a picture width x height: the scene, one
// panel per camera, the gaze-error and joint plots.
struct ViewLayout {
  cv::Rect scene;
  std::vector<cv::Rect> cameras;
  cv::Rect gaze_plot;
  cv::Rect joint_plot;
};
ViewLayout live_layout(int width, int height, size_t cameras);

// Playback's panels: the video, the two plots and the time slider.
struct PlaybackLayout {
  cv::Rect video;
  cv::Rect gaze_plot;
  cv::Rect joint_plot;
  cv::Rect slider;
};
PlaybackLayout playback_layout(int width, int height);

// Runs the scenario in a window. The run folder is the one `run` writes for the same scenario and seed: the view
// reads the loop's frames and changes nothing in them. Throws NoDisplay before anything runs when there is no
// window to be had. Returns the exit code (0; 130 when interrupted by Ctrl-C).
int view_scenario(const Scenario& scenario, const Rig& rig, const ViewOptions& options);

// Plays a finished run folder: its video with its log's plots in step and a time slider.
int view_run(const std::filesystem::path& run_dir, const ViewOptions& options);

}  // namespace gazelab
