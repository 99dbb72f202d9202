#pragma once
// What the live view and playback share: the state between the window and the loop, plot histories, map grids.

#include <condition_variable>
#include <limits>
#include <mutex>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "gazelab/sim/view_canvas.hpp"
#include "window.hpp"

namespace gazelab::view {

struct Move {
  CameraMove how;
  double dx, dy;
};

// Between the window (main thread) and the loop (its own): the latest picture one way, the controls the other.
struct Shared {
  std::mutex mutex;
  std::condition_variable changed;
  cv::Mat picture;      // the latest, BGR
  std::string caption;  // what it shows, in a line: time, frame, state, run folder
  long published = 0;   // pictures composed so far
  bool paused = false;
  long steps = 0;         // frames to let through while paused
  double speed = 1.0;     // times real time; 0: as fast as it goes
  bool reanchor = false;  // the pace changed: real time counts from here
  bool help = false;      // the keys and mouse, drawn (they are while paused)
  bool maps = false;      // the tracker's inner pictures instead of the cameras'
  bool redraw = false;    // paused, something to draw anew (the camera moved, the maps toggled)
  bool reset = false;
  bool quit = false;
  bool finished = false;
  std::vector<Move> moves;
  std::string error;

  std::string status() const;  // with the mutex held
};

// The log's columns the plots show: each camera's gaze error and each joint's position (both degrees in log.csv).
inline constexpr std::string_view kGazeColumn = "_gaze_err_deg";
inline constexpr std::string_view kPositionColumn = "_pos";

inline constexpr const char* kLiveHelp =
    "space pause   right step   - slower   = faster   0 fastest   1 real time   backspace reset   m maps   h keys   "
    "esc quit\n"
    "mouse: left rotate, right pan (shift: horizontal), wheel or middle zoom";
inline constexpr const char* kPlaybackHelp =
    "space play/pause   left/right step   home/end   - slower   = faster   click or drag the bar to seek   esc quit";

// The pace keys: half and twice the speed (times real time), from 1/64 to 16; from "as fast as it goes" (0), slower
// is real time and faster stays.
double slower(double speed);
double faster(double speed);

// The last picture composed (empty before the first).
cv::Mat latest(Shared& shared);

// Keys and mouse in the live view: the controls above, camera drags and the wheel inside the scene.
void connect_live(Window& window, Shared& shared, const cv::Rect& scene);

// Named values per instant, kept for the plots.
class History {
 public:
  using Values = std::vector<std::pair<std::string, double>>;
  void add(double t, const Values& gaze, const Values& joints);
  // The last `seconds` of it (all by default).
  Plot gaze(const std::string& title, double seconds = std::numeric_limits<double>::infinity()) const;
  Plot joints(const std::string& title, double seconds = std::numeric_limits<double>::infinity()) const;
  size_t size() const { return t_.size(); }
  double time(size_t i) const { return t_[i]; }

 private:
  Plot window(const std::vector<PlotLine>& lines, const std::string& title, double seconds) const;
  std::vector<float> t_;
  std::vector<PlotLine> gaze_, joints_;
};

// Pictures laid out in a grid over area, each as large as the grid allows: (where, name, picture) each.
std::vector<std::tuple<cv::Rect, std::string, cv::Mat>> grid(
    const cv::Rect& area, const std::vector<std::pair<std::string, cv::Mat>>& pictures);

}  // namespace gazelab::view
