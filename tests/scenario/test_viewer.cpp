// gazelab view under a virtual X server (Debian's xvfb-run): the window's own pixels, saved by --screenshot, show
// the scene and every camera; the run folder it writes is run's, byte for byte; without a display it says so.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "gazelab/core/process.hpp"
#include "gazelab/view/viewer.hpp"

namespace fs = std::filesystem;
using namespace gazelab;

namespace {

constexpr int kWidth = 1280, kHeight = 720;  // the viewer's picture, and so the window's
const std::string kPendulum = std::string(GAZELAB_DATA_DIR) + "/scenarios/uc9_pendulum.yaml";

fs::path scratch_dir() { return fs::temp_directory_path() / ("gazelab_view_" + std::to_string(getpid())); }

fs::path scratch(const std::string& name) {
  fs::create_directories(scratch_dir());
  return scratch_dir() / name;
}

// The scratch folder goes when every test passed, and stays to be looked at when one failed.
class Scratch : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    if (::testing::UnitTest::GetInstance()->Passed()) fs::remove_all(scratch_dir(), ec);
  }
};
const auto* const kScratch = ::testing::AddGlobalTestEnvironment(new Scratch);

// gazelab with these arguments under its own X server: a display number from this test's pid, so that two tests
// run side by side never meet on one (xvfb-run -a guesses and races).
int gazelab_in_x(std::vector<std::string> args, std::string* output) {
  std::vector<std::string> argv{"/usr/bin/xvfb-run",
                                "-n",
                                std::to_string(100 + getpid() % 20000),
                                "-s",
                                "-noreset -screen 0 " + std::to_string(kWidth) + "x" + std::to_string(kHeight) + "x24",
                                GAZELAB_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process({.argv = argv, .env = {}, .output = {}}, output);
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Grey-level standard deviation inside r: a uniform (blank) panel has 0; a rendered room or camera image tens.
double spread(const cv::Mat& shot, const cv::Rect& r) {
  cv::Mat grey;
  cv::cvtColor(shot(r), grey, cv::COLOR_BGR2GRAY);
  cv::Scalar mean, sd;
  cv::meanStdDev(grey, mean, sd);
  return sd[0];
}

// The middle of a panel, clear of the text drawn over its corners (status, help, camera names).
cv::Rect middle(const cv::Rect& r) { return {r.x + r.width / 10, r.y + r.height / 4, r.width * 8 / 10, r.height / 2}; }

// A rendered picture spreads its grey levels over tens of levels (the uc9 room's checkers, walls, the ball); the
// window's clear colour and a panel's flat background have none. 8 levels leaves room for a dim scene.
constexpr double kMinSpread = 8.0;

::testing::AssertionResult shows_scene_and_cameras(const fs::path& screenshot, size_t cameras) {
  const cv::Mat shot = cv::imread(screenshot.string());
  if (shot.empty()) return ::testing::AssertionFailure() << "no screenshot at " << screenshot;
  if (shot.cols != kWidth || shot.rows != kHeight)
    return ::testing::AssertionFailure() << "screenshot is " << shot.cols << "x" << shot.rows;
  const ViewLayout layout = live_layout(kWidth, kHeight, cameras);
  if (layout.cameras.size() != cameras) return ::testing::AssertionFailure() << "layout has no panel per camera";
  const double scene = spread(shot, middle(layout.scene));
  if (scene < kMinSpread) return ::testing::AssertionFailure() << "scene panel blank (spread " << scene << ")";
  for (size_t c = 0; c < cameras; ++c) {
    const double s = spread(shot, middle(layout.cameras[c]));
    if (s < kMinSpread) return ::testing::AssertionFailure() << "camera panel " << c << " blank (spread " << s << ")";
  }
  return ::testing::AssertionSuccess() << "scene spread " << scene;
}

}  // namespace

TEST(Viewer, ScreenshotShowsTheSceneAndEachCamera) {
  const fs::path shot = scratch("pendulum.png");
  std::string out;
  ASSERT_EQ(gazelab_in_x({"view", kPendulum, "--frames", "30", "--screenshot", shot.string(), "--no-report", "--out",
                          scratch("run30").string()},
                         &out),
            0)
      << out;
  EXPECT_TRUE(shows_scene_and_cameras(shot, 2)) << out;
  // The run folder holds the 30 frames shown and is complete (renamed from .partial).
  EXPECT_TRUE(fs::is_regular_file(scratch("run30") / "summary.json"));
}

// Twin: before the first frame nothing is drawn, and the same check finds the panels blank.
TEST(Viewer, ScreenshotBeforeAnyFrameIsBlank) {
  const fs::path shot = scratch("none.png");
  std::string out;
  ASSERT_EQ(gazelab_in_x({"view", kPendulum, "--frames", "0", "--screenshot", shot.string(), "--no-report", "--out",
                          scratch("run0").string()},
                         &out),
            0)
      << out;
  EXPECT_FALSE(shows_scene_and_cameras(shot, 2));
}

namespace {

// Every file of a run folder but summary.json (its wall times differ from run to run) and what differs from b's.
std::vector<std::string> differences(const fs::path& a, const fs::path& b, size_t* compared) {
  std::vector<std::string> out;
  *compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    if (rel == "summary.json") continue;
    ++*compared;
    if (!fs::is_regular_file(b / rel) || read_file(e.path()) != read_file(b / rel)) out.push_back(rel.string());
  }
  return out;
}

}  // namespace

// The loop's data does not depend on being watched: view's run folder is run's, byte for byte (lockstep): log.csv,
// video.avi, the recorded frames, the resolved scenario, rig and head.
TEST(Viewer, RunFolderIsByteIdenticalToRun) {
  std::string out;
  const std::vector<std::string> common{kPendulum, "--set", "duration=1.5", "--set", "record.frames=true",
                                        "--seed",  "7",     "--no-report"};
  auto with = [&](std::vector<std::string> head, std::vector<std::string> tail) {
    head.insert(head.end(), common.begin(), common.end());
    head.insert(head.end(), tail.begin(), tail.end());
    return head;
  };
  ASSERT_EQ(run_process(
                {.argv = with({GAZELAB_BINARY, "run"}, {"--out", scratch("by_run").string()}), .env = {}, .output = {}},
                &out),
            0)
      << out;
  ASSERT_EQ(gazelab_in_x(with({"view"}, {"--frames", "1000000", "--out", scratch("by_view").string()}), &out), 0)
      << out;
  // Twin: the same comparison tells a run of another scenario apart (the ball's swing 30 px instead of 40).
  ASSERT_EQ(gazelab_in_x(with({"view"}, {"--frames", "1000000", "--set", "stimulus.amplitude_px=30", "--out",
                                         scratch("by_view_other").string()}),
                         &out),
            0)
      << out;
  const std::string log = read_file(scratch("by_run") / "log.csv");
  ASSERT_GT(std::count(log.begin(), log.end(), '\n'), 45);  // header + 45 frames (1.5 s at 30 Hz)
  size_t compared = 0;
  const auto same = differences(scratch("by_run"), scratch("by_view"), &compared);
  EXPECT_GE(compared, 50u) << "log, video, scenario, rig, head and 45 frames of each eye";
  EXPECT_TRUE(same.empty()) << same.front();
  const auto other = differences(scratch("by_run"), scratch("by_view_other"), &compared);
  EXPECT_FALSE(other.empty());
  EXPECT_NE(std::find(other.begin(), other.end(), "log.csv"), other.end());
}

TEST(Viewer, WithoutADisplaySaysSoInOneLine) {
  std::string out;
  const fs::path dir = scratch("no_display");
  const int rc =
      run_process({.argv = {"/usr/bin/env", "-u", "DISPLAY", GAZELAB_BINARY, "view", kPendulum, "--out", dir.string()},
                   .env = {},
                   .output = {}},
                  &out);
  EXPECT_EQ(rc, 2) << out;
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_NE(out.find("no display"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir)) << "a run folder was started";
}

namespace {

// A short run with its video, to play back.
fs::path recorded_run() {
  static const fs::path dir = [] {
    const fs::path d = scratch("recorded");
    std::string out;
    const int rc = run_process(
        {.argv = {GAZELAB_BINARY, "run", kPendulum, "--set", "duration=1", "--no-report", "--out", d.string()},
         .env = {},
         .output = {}},
        &out);
    EXPECT_EQ(rc, 0) << out;
    return d;
  }();
  return dir;
}

// The slider's filled share: its middle row's pixels in the fill colour (MuJoCo's rectangle, 0.35 0.6 0.9).
double slider_fill(const cv::Mat& shot, const cv::Rect& slider) {
  const int y = slider.y + slider.height / 2;
  int filled = 0;
  for (int x = slider.x; x < slider.x + slider.width; ++x) {
    const cv::Vec3b p = shot.at<cv::Vec3b>(y, x);
    filled += std::abs(p[0] - 230) < 12 && std::abs(p[1] - 153) < 12 && std::abs(p[2] - 89) < 12;
  }
  return static_cast<double>(filled) / slider.width;
}

}  // namespace

// Playback: the video panel shows the recorded frames, and the slider stands where the frame shown is.
TEST(Viewer, PlaysARunFolderInStep) {
  const fs::path run = recorded_run(), shot = scratch("played.png");
  std::string out;
  ASSERT_EQ(gazelab_in_x({"view", run.string(), "--frames", "16", "--screenshot", shot.string()}, &out), 0) << out;
  const cv::Mat img = cv::imread(shot.string());
  ASSERT_FALSE(img.empty());
  const PlaybackLayout layout = playback_layout(kWidth, kHeight);
  EXPECT_GT(spread(img, middle(layout.video)), kMinSpread);
  // 16 pictures: frames 0..15 of 30 (1 s at 30 Hz), so the slider is 15/29 full, to the bar's pixel.
  EXPECT_NEAR(slider_fill(img, layout.slider), 15.0 / 29.0, 2.0 / layout.slider.width);
}

// Twin: with no frame played the same checks fail: a blank video panel, an empty slider.
TEST(Viewer, PlaybackBeforeAnyFrameIsBlank) {
  const fs::path run = recorded_run(), shot = scratch("played0.png");
  std::string out;
  ASSERT_EQ(gazelab_in_x({"view", run.string(), "--frames", "0", "--screenshot", shot.string()}, &out), 0) << out;
  const cv::Mat img = cv::imread(shot.string());
  ASSERT_FALSE(img.empty());
  const PlaybackLayout layout = playback_layout(kWidth, kHeight);
  EXPECT_LT(spread(img, middle(layout.video)), kMinSpread);
  EXPECT_LT(slider_fill(img, layout.slider), 1.0 / layout.slider.width);
}

TEST(Viewer, ARunFolderWithoutVideoIsRefused) {
  const fs::path dir = scratch("no_video");
  fs::create_directories(dir);
  fs::copy_file(recorded_run() / "log.csv", dir / "log.csv", fs::copy_options::overwrite_existing);
  std::string out;
  EXPECT_EQ(gazelab_in_x({"view", dir.string(), "--frames", "1"}, &out), 2) << out;
  EXPECT_NE(out.find("video.avi is missing"), std::string::npos) << out;
}

namespace {

// The camera panels' column, as a saliency map fills it: mostly black (no saliency) with a bright blob (the ball).
// The room a camera sees has no black and few bright pixels.
struct Darkness {
  double black_share;   // grey < 10
  double bright_share;  // grey > 200
};
Darkness darkness(const fs::path& screenshot) {
  const cv::Mat shot = cv::imread(screenshot.string());
  const ViewLayout layout = live_layout(kWidth, kHeight, 2);
  cv::Mat g;
  cv::cvtColor(shot(layout.cameras[0] | layout.cameras[1]), g, cv::COLOR_BGR2GRAY);
  const double n = static_cast<double>(g.total());
  return {cv::countNonZero(g < 10) / n, cv::countNonZero(g > 200) / n};
}

}  // namespace

// Key m (here --maps, its starting state): the dominant tracker's saliency maps in place of the camera images.
TEST(Viewer, MapsShowTheTrackersSaliency) {
  const fs::path maps = scratch("maps.png"), cameras = scratch("cameras.png");
  std::string out;
  ASSERT_EQ(gazelab_in_x({"view", kPendulum, "--frames", "30", "--maps", "--screenshot", maps.string(), "--no-report",
                          "--out", scratch("maps_run").string()},
                         &out),
            0)
      << out;
  // Twin: the same frames with the camera images.
  ASSERT_EQ(gazelab_in_x({"view", kPendulum, "--frames", "30", "--screenshot", cameras.string(), "--no-report", "--out",
                          scratch("cameras_run").string()},
                         &out),
            0)
      << out;
  const Darkness with = darkness(maps), without = darkness(cameras);
  // Measured: 0.55 of the column black with the maps (their empty saliency), none with the cameras; 0.4% bright.
  EXPECT_GT(with.black_share, 0.2);
  EXPECT_GT(with.bright_share, 0.0005) << "all black: no saliency drawn";
  EXPECT_LT(without.black_share, 0.2);
}

namespace {

// A virtual X server of the test's own, and keys typed into the viewer's window through it (Debian's xdotool).
// Xvfb picks a free display itself and writes its number (-displayfd) once it takes connections, so two tests side
// by side never share one and none starts before its server is up, however slowly a loaded machine starts it.
// -noreset: by default the server resets when its last client leaves, and a client that connects during the reset
// is refused. The test's first xdotool call and the viewer's start race so, and the viewer then found no display
// (CI, stop 30: "X11: Failed to open display :0" on a server that had announced :0).
class XServer {
 public:
  XServer() {
    static int servers = 0;
    const fs::path said = scratch("xvfb-" + std::to_string(servers++) + ".out");
    pid_ = spawn(
        {.argv = {"/usr/bin/Xvfb", "-displayfd", "1", "-noreset", "-nolisten", "tcp", "-screen", "0", "1280x720x24"},
         .env = {},
         .output = said});
    for (int i = 0; i < 600 && display_.empty(); ++i) {  // up to 30 s
      std::istringstream lines(read_file(said));
      for (std::string line; std::getline(lines, line) && display_.empty();)
        if (!lines.eof() && !line.empty() && line.find_first_not_of("0123456789") == std::string::npos)
          display_ = ":" + line;
      if (display_.empty()) usleep(50000);
    }
    EXPECT_FALSE(display_.empty()) << "Xvfb did not start: " << read_file(said);
  }
  ~XServer() {
    kill(pid_, SIGTERM);
    wait_for(pid_);
  }
  const std::string& display() const { return display_; }
  std::string xdotool(std::vector<std::string> args) const {
    args.insert(args.begin(), "/usr/bin/xdotool");
    std::string out;
    return run_process({.argv = args, .env = {{"DISPLAY", display_}}, .output = {}}, &out) == 0 ? out : "";
  }

 private:
  std::string display_;
  pid_t pid_ = -1;
};

// The window's title: "gazelab view: NAME | t 1.433 s | frame 43 | paused | FOLDER".
struct Title {
  double t = -1.0;
  long frame = -1;
  std::string text;
};
Title read_title(const XServer& x) {
  Title title;
  title.text = x.xdotool({"search", "--name", "gazelab view", "getwindowname"});
  const auto at = title.text.find("| t ");
  if (at != std::string::npos) std::sscanf(title.text.c_str() + at, "| t %lf s | frame %ld", &title.t, &title.frame);
  return title;
}

// Waits (up to 20 s) for the title to meet a condition; returns the title that did, or the last one.
template <class Condition>
Title await_title(const XServer& x, Condition ok) {
  Title title;
  for (int i = 0; i < 400; ++i) {
    title = read_title(x);
    if (ok(title)) break;
    usleep(50000);
  }
  return title;
}

bool has(const Title& t, const std::string& text) { return t.text.find(text) != std::string::npos; }

// Waits (as await_title) for the title to hold this text.
Title await_text(const XServer& x, const std::string& text) {
  return await_title(x, [&](const Title& t) { return has(t, text); });
}

// The viewer's window id (empty when there is none).
std::string window_of(const XServer& x) {
  const std::string found = x.xdotool({"search", "--name", "gazelab view"});
  return found.substr(0, found.find('\n'));
}

// Focuses the viewer's window, so the keys typed next reach it.
void focus(const XServer& x) {
  const std::string window = window_of(x);
  ASSERT_FALSE(window.empty());
  x.xdotool({"windowfocus", "--sync", window});
}

}  // namespace

// The keys a user presses, through a real X server: Space pauses the loop (the twin: before it, time runs on), Right
// lets exactly one frame through, Backspace starts the scenario again in a fresh folder, Esc ends it; both folders
// complete.
TEST(Viewer, KeysPauseStepResetAndQuit) {
  const XServer x;
  const fs::path dir = scratch("keys");
  const pid_t viewer = spawn({.argv = {GAZELAB_BINARY, "view", kPendulum, "--no-report", "--out", dir.string()},
                              .env = {{"DISPLAY", x.display()}},
                              .output = scratch("keys.log")});
  const Title running = await_title(x, [](const Title& t) { return t.t > 0.3; });
  ASSERT_GT(running.t, 0.3) << "no frame shown: " << running.text
                            << "; the viewer said: " << read_file(scratch("keys.log"));
  focus(x);
  // Unpaused, the loop goes on (waited for, up to 20 s: how soon is the machine's load's to say).
  const Title later = await_title(x, [&](const Title& t) { return t.t > running.t + 0.2; });
  EXPECT_GT(later.t, running.t + 0.2) << "unpaused, the loop runs: " << later.text;

  x.xdotool({"key", "space"});
  const Title paused = await_text(x, "| paused |");
  ASSERT_NE(paused.text.find("| paused |"), std::string::npos) << paused.text;
  usleep(500000);
  EXPECT_EQ(read_title(x).t, paused.t) << "paused, the loop waits";

  x.xdotool({"key", "Right"});
  const Title stepped = await_title(x, [&](const Title& t) { return t.frame != paused.frame; });
  EXPECT_EQ(stepped.frame, paused.frame + 1) << stepped.text;
  EXPECT_NEAR(stepped.t - paused.t, 1.0 / 30, 1e-3);
  usleep(300000);
  EXPECT_EQ(read_title(x).frame, stepped.frame) << "one step is one frame";

  x.xdotool({"key", "BackSpace"});
  const fs::path again = dir.string() + "-2";
  const Title reset = await_title(x, [&](const Title& t) { return t.text.find(again.string()) != std::string::npos; });
  EXPECT_EQ(reset.frame, 0) << reset.text;

  x.xdotool({"key", "Escape"});
  EXPECT_EQ(wait_for(viewer), 0) << read_file(scratch("keys.log"));
  for (const fs::path& d : {dir, again}) {
    ASSERT_TRUE(fs::is_regular_file(d / "summary.json")) << d;
    EXPECT_NE(read_file(d / "summary.json").find("\"interrupted\""), std::string::npos) << d;
  }
}

namespace {

// How far the loop's time runs on per second of wall time, over a second or a little more: the wall time is
// measured from one reading of the title to the next, so a slow reading (xdotool on a loaded machine) does not pass
// for a fast loop.
double pace_over_a_second(const XServer& x) {
  const Title before = read_title(x);
  const auto start = std::chrono::steady_clock::now();
  usleep(1000000);
  const Title after = read_title(x);
  return (after.t - before.t) / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

// The speed keys, through a real X server: - halves the pace (0.5x: the loop's time runs at most 0.5 s a second of
// wall time, give or take the frame each reading of the title may lag by), = doubles it, 0 lets it run as fast as it
// goes, 1 goes back to real time, each shown in the title; m swaps the camera images for the tracker's maps (the
// screenshot at Esc, checked as in MapsShowTheTrackersSaliency, whose twin holds the camera images to the same bounds).
TEST(Viewer, KeysSetTheSpeedAndShowTheMaps) {
  const XServer x;
  const fs::path dir = scratch("speed"), shot = scratch("speed.png");
  const pid_t viewer = spawn(
      {.argv = {GAZELAB_BINARY, "view", kPendulum, "--no-report", "--out", dir.string(), "--screenshot", shot.string()},
       .env = {{"DISPLAY", x.display()}},
       .output = scratch("speed.log")});
  const Title running = await_title(x, [](const Title& t) { return t.t > 0.3; });
  ASSERT_GT(running.t, 0.3) << "no frame shown: " << running.text
                            << "; the viewer said: " << read_file(scratch("speed.log"));
  ASSERT_TRUE(has(running, "| running at 1x real time |")) << running.text;
  focus(x);

  x.xdotool({"key", "minus"});
  const Title half = await_text(x, "| running at 0.5x real time |");
  ASSERT_TRUE(has(half, "| running at 0.5x real time |")) << half.text;
  EXPECT_LE(pace_over_a_second(x), 0.5 + 2.0 / 30) << "at half speed";

  x.xdotool({"key", "equal"});
  x.xdotool({"key", "equal"});
  const Title twice = await_text(x, "| running at 2x real time |");
  EXPECT_TRUE(has(twice, "| running at 2x real time |")) << twice.text;
  x.xdotool({"key", "0"});
  const Title fastest = await_text(x, "| running as fast as it goes |");
  EXPECT_TRUE(has(fastest, "| running as fast as it goes |")) << fastest.text;
  x.xdotool({"key", "1"});
  const Title real = await_text(x, "| running at 1x real time |");
  EXPECT_TRUE(has(real, "| running at 1x real time |")) << real.text;

  x.xdotool({"key", "m"});
  const Title mapped = await_title(x, [&](const Title& t) { return t.frame > real.frame + 3; });
  EXPECT_GT(mapped.frame, real.frame + 3) << "the loop stopped: " << mapped.text;
  x.xdotool({"key", "Escape"});
  ASSERT_EQ(wait_for(viewer), 0) << read_file(scratch("speed.log"));
  const Darkness maps = darkness(shot);
  EXPECT_GT(maps.black_share, 0.2) << "the camera images, not the maps";
  EXPECT_GT(maps.bright_share, 0.0005) << "all black: no saliency drawn";
}

// Playback's keys, read back from its title ("gazelab view: FOLDER | frame K / LAST | state"): End shows the last
// frame (where playing stops by itself), Home the first, Right and Left step one frame (paused), - then Space plays
// at half speed and Space pauses it before the end (28 frames take 1.9 s at 0.5x), = twice sets 2x for the next
// Space, Esc ends it.
TEST(Viewer, PlaybackKeysSeekStepAndSetTheSpeed) {
  const fs::path run = recorded_run();  // 1 s: frames 0..29
  const XServer x;
  const pid_t viewer = spawn({.argv = {GAZELAB_BINARY, "view", run.string()},
                              .env = {{"DISPLAY", x.display()}},
                              .output = scratch("playback_keys.log")});
  const auto frame_is = [&](const std::string& which) { return await_text(x, "| frame " + which + " / 29 |"); };
  const Title started = await_text(x, "| frame ");
  ASSERT_TRUE(has(started, "| playing at 1x")) << started.text;
  focus(x);

  x.xdotool({"key", "End"});
  const Title last = frame_is("29");
  EXPECT_TRUE(has(last, "| frame 29 / 29 | paused")) << "the end stops it: " << last.text;
  x.xdotool({"key", "Home"});
  EXPECT_TRUE(has(frame_is("0"), "| frame 0 / 29 | paused"));
  x.xdotool({"key", "Right"});
  x.xdotool({"key", "Right"});
  EXPECT_TRUE(has(frame_is("2"), "| frame 2 / 29 | paused"));
  x.xdotool({"key", "Left"});
  EXPECT_TRUE(has(frame_is("1"), "| frame 1 / 29 | paused"));
  usleep(300000);
  EXPECT_TRUE(has(read_title(x), "| frame 1 / 29 | paused")) << "paused, it stays";

  x.xdotool({"key", "minus"});
  x.xdotool({"key", "space"});
  const Title half = await_text(x, "| playing at 0.5x");
  EXPECT_TRUE(has(half, "| playing at 0.5x")) << half.text;
  x.xdotool({"key", "space"});
  const Title stopped = await_text(x, "| paused");
  EXPECT_TRUE(has(stopped, "| paused")) << stopped.text;
  EXPECT_FALSE(has(stopped, "| frame 29 / 29")) << "it ran to the end instead of pausing: " << stopped.text;
  x.xdotool({"key", "equal"});
  x.xdotool({"key", "equal"});
  x.xdotool({"key", "space"});
  const Title twice = await_text(x, "| playing at 2x");
  EXPECT_TRUE(has(twice, "| playing at 2x")) << twice.text;
  x.xdotool({"key", "Escape"});
  EXPECT_EQ(wait_for(viewer), 0) << read_file(scratch("playback_keys.log"));
}

namespace {

// The scene panel of the live view's screenshot at Esc, paused a moment after it starts, with or without the mouse
// turning (a left drag across the panel) and zooming (three wheel steps) its free camera while paused.
cv::Mat scene_at_escape(const std::string& name, bool mouse) {
  const XServer x;
  const fs::path shot = scratch(name + ".png");
  const pid_t viewer = spawn({.argv = {GAZELAB_BINARY, "view", kPendulum, "--no-report", "--out",
                                       scratch(name).string(), "--screenshot", shot.string()},
                              .env = {{"DISPLAY", x.display()}},
                              .output = scratch(name + ".log")});
  const Title running = await_title(x, [](const Title& t) { return t.t > 0.3; });
  EXPECT_GT(running.t, 0.3) << "no frame shown: " << running.text
                            << "; the viewer said: " << read_file(scratch(name + ".log"));
  focus(x);
  x.xdotool({"key", "space"});
  await_text(x, "| paused |");
  const ViewLayout layout = live_layout(kWidth, kHeight, 2);
  if (mouse) {
    const std::string id = window_of(x);
    const cv::Point c = (layout.scene.tl() + layout.scene.br()) / 2;
    x.xdotool({"mousemove", "--window", id, std::to_string(c.x), std::to_string(c.y), "mousedown", "1", "mousemove",
               "--window", id, std::to_string(c.x + 300), std::to_string(c.y + 60), "mouseup", "1"});
    for (int i = 0; i < 3; ++i) x.xdotool({"click", "--window", id, "4"});
  }
  usleep(800000);  // the paused loop redraws on each move
  x.xdotool({"key", "Escape"});
  EXPECT_EQ(wait_for(viewer), 0) << read_file(scratch(name + ".log"));
  const cv::Mat img = cv::imread(shot.string());
  EXPECT_FALSE(img.empty());
  return img.empty() ? cv::Mat() : img(layout.scene).clone();
}

// The share of the panel's pixels that differ by more than 40 grey levels between two pictures.
double changed_share(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat d, g;
  cv::absdiff(a, b, d);
  cv::cvtColor(d, g, cv::COLOR_BGR2GRAY);
  return static_cast<double>(cv::countNonZero(g > 40)) / static_cast<double>(g.total());
}

}  // namespace

// The mouse in the scene: the drag turns the free camera and the wheel zooms it, which moves every edge of the room
// in the panel; the twin, a second run without the mouse, differs from the first only where the ball and the time
// and frame text stand (they pause at slightly different frames): under 5% of the panel (the ball covers about 1%).
// Turned and zoomed, at least twice that bound changes.
TEST(Viewer, TheMouseTurnsAndZoomsTheScene) {
  const cv::Mat still = scene_at_escape("still", false), again = scene_at_escape("again", false),
                turned = scene_at_escape("turned", true);
  ASSERT_FALSE(still.empty() || again.empty() || turned.empty());
  const double unmoved = changed_share(still, again), moved = changed_share(still, turned);
  std::printf("changed: %.4f without the mouse, %.4f with it\n", unmoved, moved);
  EXPECT_LT(unmoved, 0.05);
  EXPECT_GT(moved, 0.1);
}
