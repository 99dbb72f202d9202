#pragma once
// Degrees appear only in files people write and in reports; inside, angles are radians.

#include <numbers>

namespace gazelab {

constexpr double deg2rad(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double rad2deg(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace gazelab
