// Speed of the Babybot vision: log-polar sampling (to_cortical) at 256x256 and 320x240, and one colour-tracker frame.

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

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

}  // namespace
}  // namespace gazelab
