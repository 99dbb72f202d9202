// Speed of the Babybot vision: log-polar sampling (to_cortical) at 256x256 and 320x240, and one colour-tracker frame.

#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "gazelab/vision/colour_tracker.hpp"
#include "gazelab/vision/logpolar.hpp"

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

}  // namespace
}  // namespace gazelab
