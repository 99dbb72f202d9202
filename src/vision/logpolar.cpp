#include "gazelab/vision/logpolar.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace gazelab {

LogPolarOptions layout_of(const CameraSpec& camera, LogPolarOptions base) {
  base.rings = camera.rings;
  base.sectors = camera.sectors;
  base.fovea_rings = camera.fovea_rings;
  return base;
}

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kField = 21;  // bits a channel in a packed B, G, R sum

// robotology's logpolar library: the ring ratio that makes cells about square, and its fovea size.
double square_cell_ratio(int sectors) {
  const double s = std::sin(std::numbers::pi / sectors);
  return (1.0 + s) / (1.0 - s);
}

}  // namespace

LogPolarSampler::LogPolarSampler(int width, int height, LogPolarOptions options)
    : LogPolarSampler(width, height, Eigen::Vector2d((width - 1) / 2.0, (height - 1) / 2.0), options) {}

LogPolarSampler::LogPolarSampler(int width, int height, const Eigen::Vector2d& centre, LogPolarOptions options)
    : options_(options), width_(width), height_(height), centre_(centre) {
  const int R = options_.rings, N = options_.sectors;
  if (width <= 0 || height <= 0) throw std::invalid_argument("log-polar: the image size must be positive");
  if (R < 1 || N < 1) throw std::invalid_argument("log-polar: rings and sectors must be at least 1");
  if (!(options_.rho_max_fraction > 0.0)) throw std::invalid_argument("log-polar: rho_max_fraction must be positive");
  const double lambda = square_cell_ratio(N);
  fovea_ = options_.fovea_rings >= 0 ? options_.fovea_rings : static_cast<int>(std::floor(lambda / (lambda - 1.0)));
  if (options_.fovea_rings < 0) fovea_ = std::min(fovea_, R);
  if (fovea_ > R) throw std::invalid_argument("log-polar: more fovea rings than rings");
  rho_max_ = options_.rho_max_fraction * std::min(width, height) / 2.0;
  a_ = fovea_ > 0 ? 1.0 + 1.0 / fovea_ : lambda;
  log_a_ = std::log(a_);
  rho0_ = rho_max_ / std::pow(a_, R - fovea_);
  d_ = fovea_ > 0 ? rho0_ / fovea_ : 0.0;

  const int cells = R * N;
  cell_of_pixel_.assign(static_cast<size_t>(width) * height, -1);
  row_runs_.assign(height + 1, 0);
  span_begin_.assign(height, 0);
  span_end_.assign(height, 0);
  area_.assign(cells, 0);
  std::vector<Eigen::Vector2d> sum(cells, Eigen::Vector2d::Zero());
  for (int y = 0; y < height; ++y) {
    int first = width, last = -1;
    for (int x = 0; x < width; ++x) {
      const auto cell = cell_of(Eigen::Vector2d(x, y));
      if (!cell) continue;
      const int i = index(cell->ring, cell->sector);
      cell_of_pixel_[static_cast<size_t>(y) * width + x] = i;
      if (runs_.size() > static_cast<size_t>(row_runs_[y]) && runs_.back().cell == i &&
          runs_.back().x + runs_.back().length == x)
        ++runs_.back().length;
      else
        runs_.push_back({x, 1, i});
      ++area_[i];
      sum[i] += Eigen::Vector2d(x, y);
      first = std::min(first, x);
      last = x;
    }
    span_begin_[y] = first;
    span_end_[y] = std::max(first, last + 1);
    row_runs_[y + 1] = static_cast<int>(runs_.size());
  }
  const int largest = *std::max_element(area_.begin(), area_.end());
  packed_ = 255.0 * std::max(width, largest) < double(uint64_t(1) << kField);
  inverse_area_.assign(cells, 0.0f);
  sample_.assign(cells, 0);
  centroid_.assign(cells, Eigen::Vector2d::Zero());
  for (int r = 0; r < R; ++r) {
    const double rho = 0.5 * (ring_inner_radius(r) + ring_outer_radius(r));
    for (int s = 0; s < N; ++s) {
      const int i = index(r, s);
      const double theta = kTwoPi * (s + 0.5) / N;
      const Eigen::Vector2d geometric = centre_ + rho * Eigen::Vector2d(std::cos(theta), std::sin(theta));
      const int x = std::clamp(static_cast<int>(std::lround(geometric.x())), 0, width - 1);
      const int y = std::clamp(static_cast<int>(std::lround(geometric.y())), 0, height - 1);
      sample_[i] = y * width + x;
      if (area_[i] > 0) {
        inverse_area_[i] = 1.0f / static_cast<float>(area_[i]);
        centroid_[i] = sum[i] / area_[i];
      } else {
        centroid_[i] = geometric;
      }
    }
  }
}

int LogPolarSampler::index(int ring, int sector) const {
  if (ring < 0 || ring >= options_.rings || sector < 0 || sector >= options_.sectors)
    throw std::out_of_range("log-polar: no such cell");
  return ring * options_.sectors + sector;
}

double LogPolarSampler::ring_inner_radius(int ring) const {
  if (ring <= 0) return fovea_ > 0 ? 0.0 : rho0_;
  if (ring >= options_.rings) return rho_max_;
  if (ring <= fovea_) return ring * d_;
  return rho0_ * std::pow(a_, ring - fovea_);
}

int LogPolarSampler::ring_of(double rho) const {
  if (rho >= rho_max_) return -1;
  if (rho < rho0_) return fovea_ > 0 ? std::min(fovea_ - 1, static_cast<int>(rho / d_)) : -1;
  const int i = fovea_ + static_cast<int>(std::floor(std::log(rho / rho0_) / log_a_));
  return std::clamp(i, fovea_, options_.rings - 1);
}

std::optional<LogPolarCell> LogPolarSampler::cell_of(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d v = pixel - centre_;
  const int ring = ring_of(v.norm());
  if (ring < 0) return std::nullopt;
  double theta = std::atan2(v.y(), v.x());
  if (theta < 0.0) theta += kTwoPi;
  const int N = options_.sectors;
  const int sector = std::min(N - 1, static_cast<int>(theta * N / kTwoPi));
  return LogPolarCell{ring, sector};
}

Eigen::Vector2d LogPolarSampler::cell_centre(int ring, int sector) const { return centroid_[index(ring, sector)]; }

int LogPolarSampler::cell_area(int ring, int sector) const { return area_[index(ring, sector)]; }

cv::Mat LogPolarSampler::to_cortical(const cv::Mat& bgr) const {
  cv::Mat cortical;
  to_cortical(bgr, cortical);
  return cortical;
}

void LogPolarSampler::to_cortical(const cv::Mat& bgr, cv::Mat& cortical) const {
  if (bgr.type() != CV_8UC3 || bgr.cols != width_ || bgr.rows != height_)
    throw std::invalid_argument("log-polar: expected a CV_8UC3 image of the sampler's size");
  const int cells = options_.rings * options_.sectors;
  cortical.create(options_.rings, options_.sectors, CV_8UC3);
  uchar* out = cortical.ptr<uchar>(0);  // a fresh or reused rings x sectors Mat is continuous
  const auto copy_sample = [&](int i) {
    std::memcpy(out + 3 * i, bgr.ptr<uchar>(sample_[i] / width_) + 3 * (sample_[i] % width_), 3);
  };
  if (!options_.average) {
    for (int i = 0; i < cells; ++i) copy_sample(i);
    return;
  }
  // Cell sums from row prefix sums: per row, S[x] = the sum of the row's mapped pixels left of x, with B, G and R
  // packed in 21-bit fields of one 64-bit word (no field carries into the next while every row's and cell's sum stays
  // below 2^21, which the constructor checked); a run then adds S[end] - S[begin] to its cell. No per-pixel branch and
  // no store-to-load chain. Larger images sum each channel apart.
  std::vector<uint64_t> acc(packed_ ? cells : 3 * cells, 0);
  std::vector<uint64_t> prefix(width_ + 1, 0);
  for (int y = 0; y < height_; ++y) {
    const uchar* row = bgr.ptr<uchar>(y);
    if (packed_) {
      uint64_t* S = prefix.data();
      uint64_t sum = 0;
      S[span_begin_[y]] = 0;
      for (int x = span_begin_[y], end = span_end_[y]; x < end; ++x) {
        const uchar* p = row + 3 * x;
        sum += uint64_t(p[0]) | (uint64_t(p[1]) << kField) | (uint64_t(p[2]) << (2 * kField));
        S[x + 1] = sum;
      }
      for (int k = row_runs_[y]; k < row_runs_[y + 1]; ++k) {
        const Run& run = runs_[k];
        acc[run.cell] += S[run.x + run.length] - S[run.x];
      }
    } else {
      for (int k = row_runs_[y]; k < row_runs_[y + 1]; ++k) {
        const Run& run = runs_[k];
        uint64_t* c = acc.data() + 3 * run.cell;
        for (const uchar *p = row + 3 * run.x, *end = p + 3 * run.length; p < end; p += 3) {
          c[0] += p[0];
          c[1] += p[1];
          c[2] += p[2];
        }
      }
    }
  }
  constexpr uint64_t mask = (uint64_t(1) << kField) - 1;
  for (int i = 0; i < cells; ++i) {
    if (area_[i] == 0) {
      copy_sample(i);
      continue;
    }
    const float k = inverse_area_[i];
    for (int ch = 0; ch < 3; ++ch) {
      const uint64_t v = packed_ ? (acc[i] >> (ch * kField)) & mask : acc[3 * i + ch];
      out[3 * i + ch] = static_cast<uchar>(static_cast<float>(v) * k + 0.5f);
    }
  }
}

cv::Mat LogPolarSampler::to_cartesian(const cv::Mat& cortical) const {
  if (cortical.rows != options_.rings || cortical.cols != options_.sectors)
    throw std::invalid_argument("log-polar: expected a rings x sectors image");
  const cv::Mat src = cortical.isContinuous() ? cortical : cortical.clone();
  cv::Mat out = cv::Mat::zeros(height_, width_, cortical.type());
  const size_t bytes = src.elemSize();
  const uchar* s = src.ptr<uchar>(0);
  for (int y = 0; y < height_; ++y) {
    uchar* o = out.ptr<uchar>(y);
    const int* t = cell_of_pixel_.data() + static_cast<size_t>(y) * width_;
    for (int x = span_begin_[y]; x < span_end_[y]; ++x)
      if (t[x] >= 0) std::memcpy(o + x * bytes, s + t[x] * bytes, bytes);
  }
  return out;
}

}  // namespace gazelab
