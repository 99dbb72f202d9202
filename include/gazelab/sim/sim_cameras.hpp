#pragma once
// The head's eyes rendered off-screen (EGL) into BGR images, each with the target's ground truth.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "gazelab/core/camera.hpp"
#include "gazelab/sim/egl_context.hpp"
#include "gazelab/sim/world.hpp"

namespace gazelab {

class SimCameras : public Cameras {
 public:
  // Renders the named MJCF cameras at width x height; target gives the true target position (none: no target)
  // and target_radius its size in metres.
  SimCameras(World& world, std::vector<std::string> cameras, int width, int height,
             std::function<std::optional<Eigen::Vector3d>()> target = {}, double target_radius = 0.0);
  ~SimCameras() override;

  std::vector<std::string> names() const override { return names_; }
  std::vector<Frame> grab(double t) override;

  // One camera's frame; index into names().
  Frame render(size_t index, double t);
  // One camera's frame as render gives it (time, intrinsics, truth) but without rendering: no image.
  Frame unrendered(size_t index, double t) const;
  Intrinsics intrinsics(size_t index) const;
  // Ground truth for a world point in one camera at the world's present pose.
  GroundTruth truth_of(size_t index, const Eigen::Vector3d& point) const;
  const std::string& context_description() const { return egl_->description(); }

 private:
  Frame draw(size_t index, double t, bool update_geoms);
  Frame to_frame(size_t index, double t, const cv::Mat& rgb_top_down);

  World& world_;
  std::vector<std::string> names_;
  std::vector<int> ids_;
  int width_;
  int height_;
  std::function<std::optional<Eigen::Vector3d>()> target_;
  double target_radius_;
  std::unique_ptr<EglContext> egl_;
  struct Gl;
  std::unique_ptr<Gl> gl_;
  std::vector<unsigned char> rgb_;
};

}  // namespace gazelab
