#include "gazelab/core/camera.hpp"

#include <cmath>

namespace gazelab {

Intrinsics Intrinsics::from_fovy(int width, int height, double fovy) {
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fy = 0.5 * height / std::tan(0.5 * fovy);
  k.fx = k.fy;  // square pixels: MuJoCo derives the horizontal extent from the aspect ratio
  k.cx = 0.5 * (width - 1);
  k.cy = 0.5 * (height - 1);
  return k;
}

Eigen::Vector2d Intrinsics::project(const Eigen::Vector3d& p) const {
  return {cx + fx * p.x() / p.z(), cy + fy * p.y() / p.z()};
}

Eigen::Vector3d Intrinsics::ray(const Eigen::Vector2d& pixel) const {
  return {(pixel.x() - cx) / fx, (pixel.y() - cy) / fy, 1.0};
}

}  // namespace gazelab
