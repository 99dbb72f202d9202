#include "gazelab/core/rng.hpp"

#include <functional>
#include <string>

namespace gazelab {
namespace {
// FNV-1a: a fixed hash (std::hash may differ between library versions, which would change runs).
std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}
}  // namespace

Rng::Rng(std::uint64_t seed, std::string_view stream) : engine_(seed ^ fnv1a(stream)) {}

double Rng::uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }

double Rng::normal(double mean, double sigma) { return std::normal_distribution<double>(mean, sigma)(engine_); }

}  // namespace gazelab
