#include "gazelab/sim/sim_cameras.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace gazelab {

struct SimCameras::Gl {
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
};

SimCameras::SimCameras(World& world, std::vector<std::string> cameras, int width, int height,
                       std::function<std::optional<Eigen::Vector3d>()> target, double target_radius)
    : world_(world),
      names_(std::move(cameras)),
      width_(width),
      height_(height),
      target_(std::move(target)),
      target_radius_(target_radius) {
  const mjModel* m = world_.model();
  if (width_ > m->vis.global.offwidth || height_ > m->vis.global.offheight) {
    throw std::invalid_argument("camera resolution " + std::to_string(width_) + "x" + std::to_string(height_) +
                                " exceeds the off-screen buffer " + std::to_string(m->vis.global.offwidth) + "x" +
                                std::to_string(m->vis.global.offheight));
  }
  for (const auto& name : names_) {
    const int id = world_.camera_id(name);
    if (id < 0) throw std::invalid_argument("the model has no camera named " + name);
    ids_.push_back(id);
  }
  egl_ = std::make_unique<EglContext>();
  gl_ = std::make_unique<Gl>();
  mjv_defaultScene(&gl_->scene);
  mjv_defaultCamera(&gl_->camera);
  mjv_defaultOption(&gl_->option);
  mjr_defaultContext(&gl_->context);
  mjv_makeScene(m, &gl_->scene, 2000);
  mjr_makeContext(m, &gl_->context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->context);
  if (gl_->context.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("no off-screen framebuffer");
  // Shadows, reflections and the skybox cost most of a frame on a software renderer and add nothing here.
  gl_->scene.flags[mjRND_SHADOW] = 0;
  gl_->scene.flags[mjRND_REFLECTION] = 0;
  gl_->scene.flags[mjRND_SKYBOX] = 0;
  gl_->camera.type = mjCAMERA_FIXED;
  rgb_.resize(static_cast<size_t>(width_) * height_ * 3 * names_.size());
}

SimCameras::~SimCameras() {
  if (gl_) {
    mjr_freeContext(&gl_->context);
    mjv_freeScene(&gl_->scene);
  }
}

Intrinsics SimCameras::intrinsics(size_t index) const {
  return Intrinsics::from_fovy(width_, height_, world_.camera_fovy(ids_[index]));
}

GroundTruth SimCameras::truth_of(size_t index, const Eigen::Vector3d& point) const {
  const CameraPose pose = world_.camera_pose(ids_[index]);
  const Eigen::Vector3d pc = pose.rotation.transpose() * (point - pose.position);
  const Intrinsics K = intrinsics(index);
  GroundTruth truth;
  truth.position = point;
  truth.depth = pc.z();
  truth.angle = std::acos(std::clamp(pc.z() / pc.norm(), -1.0, 1.0));
  if (pc.z() > 0.0) {
    truth.radius_px = target_radius_ / pc.z() * K.fx;
    truth.pixel = K.project(pc);
    truth.in_view = truth.pixel.x() >= -0.5 && truth.pixel.x() <= width_ - 0.5 && truth.pixel.y() >= -0.5 &&
                    truth.pixel.y() <= height_ - 0.5;
  }
  return truth;
}

Frame SimCameras::render(size_t index, double t) { return draw(index, t, true); }

Frame SimCameras::draw(size_t index, double t, bool update_geoms) {
  mjModel* m = world_.model();
  mjData* d = world_.data();
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->context);  // another context's buffer (the viewer's) may be bound
  gl_->camera.fixedcamid = ids_[index];
  if (update_geoms) {
    mjv_updateScene(m, d, &gl_->option, nullptr, &gl_->camera, mjCAT_ALL, &gl_->scene);
  } else {
    mjv_updateCamera(m, d, &gl_->camera, &gl_->scene);  // the geoms are the same for every eye of this instant
  }
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &gl_->scene, &gl_->context);
  mjr_readPixels(rgb_.data(), nullptr, viewport, &gl_->context);

  // GL rows run bottom-up and RGB; OpenCV wants top-down BGR.
  const cv::Mat rgb(height_, width_, CV_8UC3, rgb_.data());
  cv::Mat flipped;
  cv::flip(rgb, flipped, 0);
  return to_frame(index, t, flipped);
}

std::vector<Frame> SimCameras::grab(double t) {
  std::vector<Frame> frames;
  frames.reserve(ids_.size());
  const mjModel* m = world_.model();
  const int n = static_cast<int>(ids_.size());
  if (n * width_ > m->vis.global.offwidth) {
    for (size_t i = 0; i < ids_.size(); ++i) frames.push_back(draw(i, t, i == 0));
    return frames;
  }
  // The eyes side by side in one off-screen buffer and one readback: on a software renderer the wait for the
  // pixels costs about as much as drawing them, so one wait per instant instead of one per eye.
  mjData* d = world_.data();
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->context);
  for (int i = 0; i < n; ++i) {
    gl_->camera.fixedcamid = ids_[i];
    if (i == 0)
      mjv_updateScene(world_.model(), d, &gl_->option, nullptr, &gl_->camera, mjCAT_ALL, &gl_->scene);
    else
      mjv_updateCamera(world_.model(), d, &gl_->camera, &gl_->scene);
    mjr_render(mjrRect{i * width_, 0, width_, height_}, &gl_->scene, &gl_->context);
  }
  const mjrRect all{0, 0, n * width_, height_};
  mjr_readPixels(rgb_.data(), nullptr, all, &gl_->context);
  const cv::Mat rgb(height_, n * width_, CV_8UC3, rgb_.data());
  cv::Mat flipped;
  cv::flip(rgb, flipped, 0);
  for (int i = 0; i < n; ++i) frames.push_back(to_frame(i, t, flipped(cv::Rect(i * width_, 0, width_, height_))));
  return frames;
}

Frame SimCameras::unrendered(size_t index, double t) const {
  Frame frame;
  frame.t = t;
  frame.camera = names_[index];
  frame.K = intrinsics(index);
  // A simulated frame always carries ground truth; without a target there is simply none in view.
  frame.truth = GroundTruth{};
  if (target_) {
    if (auto p = target_()) frame.truth = truth_of(index, *p);
  }
  return frame;
}

Frame SimCameras::to_frame(size_t index, double t, const cv::Mat& rgb_top_down) {
  Frame frame = unrendered(index, t);
  cv::cvtColor(rgb_top_down, frame.image, cv::COLOR_RGB2BGR);
  return frame;
}

}  // namespace gazelab
