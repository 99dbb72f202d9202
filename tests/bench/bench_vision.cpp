// Speed of the vision: the Babybot's log-polar sampling (to_cortical) at 256x256 and 320x240 and one colour-tracker
// frame; the PTZ paper's face and nose pipeline per 640x480 frame, in the search window and on the full image.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "gazelab/loop/runner.hpp"
#include "gazelab/vision/colour_tracker.hpp"
#include "gazelab/vision/logpolar.hpp"
#include "gazelab/vision/nose_tracker.hpp"

namespace gazelab {
namespace {

cv::Mat noise_image(int width, int height) {
  cv::Mat img(height, width, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(256));
  return img;
}

void BM_LogPolarToCortical(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const LogPolarSampler lp(w, h);
  const cv::Mat img = noise_image(w, h);
  cv::Mat cortical;
  for (auto _ : state) {
    lp.to_cortical(img, cortical);
    benchmark::DoNotOptimize(cortical.data);
  }
}
BENCHMARK(BM_LogPolarToCortical)->Args({256, 256})->Args({320, 240})->Unit(benchmark::kMicrosecond);

// The allocating form, as a caller that keeps no buffer gets it.
void BM_LogPolarToCorticalAllocating(benchmark::State& state) {
  const LogPolarSampler lp(256, 256);
  const cv::Mat img = noise_image(256, 256);
  for (auto _ : state) {
    cv::Mat cortical = lp.to_cortical(img);
    benchmark::DoNotOptimize(cortical.data);
  }
}
BENCHMARK(BM_LogPolarToCorticalAllocating)->Unit(benchmark::kMicrosecond);

// An orange disk sweeping over a blurred noise background, 50 frames (one period).
std::vector<Frame> sweep_frames(int width, int height) {
  cv::Mat coarse(16, 16, CV_8UC3);
  cv::randu(coarse, cv::Scalar(80, 40, 20), cv::Scalar(220, 180, 90));  // BGR: blues and greens
  cv::Mat background;
  cv::resize(coarse, background, cv::Size(width, height), 0, 0, cv::INTER_LINEAR);
  std::vector<Frame> frames(50);
  for (int k = 0; k < 50; ++k) {
    frames[k].image = background.clone();
    const double x = width / 2.0 + 0.2 * width * std::sin(2.0 * CV_PI * k / 50.0);
    cv::circle(frames[k].image, cv::Point(cvRound(x), height / 2 + 12), 16, cv::Scalar(0, 150, 255), cv::FILLED);
  }
  return frames;
}

// One frame of the colour tracker while tracking (bootstrapped first, outside the timing).
void BM_ColourTrackerFrame(benchmark::State& state) {
  ColourTrackerOptions options;
  options.logpolar = state.range(0) != 0;
  ColourTracker tracker(options);
  const auto frames = sweep_frames(256, 256);
  for (int k = 0; k < 50 && tracker.state() != ColourTracker::tracking; ++k) tracker.track(frames[k]);
  if (tracker.state() != ColourTracker::tracking) state.SkipWithError("the tracker did not start");
  size_t k = 0;
  for (auto _ : state) {
    const Target t = tracker.track(frames[k++ % frames.size()]);
    benchmark::DoNotOptimize(t.pixel.data());
  }
}
BENCHMARK(BM_ColourTrackerFrame)->Arg(1)->Arg(0)->ArgName("logpolar")->Unit(benchmark::kMicrosecond);

// 50 frames (2 s) of the left camera of tests/data/nose_frontal.yaml: a person walking 2.3 m from the PTZ rig.
const std::vector<Frame>& person_frames() {
  static const std::vector<Frame> frames = [] {
    Scenario s = load_scenario(data_dir() / "tests/data/nose_frontal.yaml", {"duration=2.0"});
    const auto dir = std::filesystem::temp_directory_path() / ("gazelab-bench-nose-" + std::to_string(::getpid()));
    std::vector<Frame> out;
    RunOptions options{.out_dir = dir};
    options.on_frame = [&](const FrameRecord& r) {
      out.push_back(r.frames[s.head.dominant_index()]);
      out.back().image = out.back().image.clone();
    };
    run_scenario(s, load_rig(s.rig), options);
    std::filesystem::remove_all(dir);
    return out;
  }();
  return frames;
}

// One frame of the nose tracker: preset paper (0) or best (1), in the search window (1) or on the full image (0),
// with the nose stage (1) or the head alone (0). The frames play forwards and back, so the head never jumps between
// frames; a miss searches the full image next, as it would live (part of a preset's cost). Counters: the share of
// frames with a head, and the mean share of the image searched.
void BM_NoseTrackerFrame(benchmark::State& state) {
  NoseTrackerOptions o = NoseTrackerOptions::preset(state.range(0) ? "best" : "paper");
  o.blazeface_model = blazeface_model_path().string();
  o.search_window = state.range(1) != 0;
  o.nose_stage = state.range(2) != 0;
  NoseTracker tracker(o, 1);
  const auto& frames = person_frames();
  const int n = static_cast<int>(frames.size()), period = 2 * n - 2;
  int k = 0, found = 0, seen = 0;
  double searched = 0.0;
  tracker.track(frames[0]);
  for (auto _ : state) {
    const int i = ++k % period;
    const Target t = tracker.track(frames[i < n ? i : period - i]);
    found += t.valid;
    searched += tracker.diagnostics()[6];
    ++seen;
    benchmark::DoNotOptimize(t.pixel.data());
  }
  state.counters["found"] = seen ? double(found) / seen : 0.0;
  state.counters["window_share"] = seen ? searched / seen : 0.0;
}
BENCHMARK(BM_NoseTrackerFrame)
    ->ArgsProduct({{0, 1}, {1, 0}, {0, 1}})
    ->ArgNames({"best", "window", "nose"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gazelab
