#pragma once
// Seeded random numbers: one engine per purpose, derived from the scenario seed, so runs repeat bit for bit.

#include <cstdint>
#include <random>
#include <string_view>

namespace gazelab {

class Rng {
 public:
  // stream separates independent uses of the same scenario seed (tracker noise, face path, ...).
  Rng(std::uint64_t seed, std::string_view stream);
  double uniform(double lo, double hi);
  double normal(double mean, double sigma);

 private:
  std::mt19937_64 engine_;
};

}  // namespace gazelab
