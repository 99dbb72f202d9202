#pragma once
// Pinhole intrinsics, camera frames with optional ground truth, tracker targets, and the Cameras interface.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gazelab {

// Pixel coordinates: x right, y down, (0,0) at the centre of the top-left pixel, so the image centre of a
// symmetric frustum is ((W-1)/2, (H-1)/2). Camera coordinates follow OpenCV: x right, y down, z forward.
struct Intrinsics {
  int width = 0;
  int height = 0;
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;

  // Symmetric frustum with vertical field of view fovy (radians), as MuJoCo renders it.
  static Intrinsics from_fovy(int width, int height, double fovy);
  Eigen::Vector2d project(const Eigen::Vector3d& p_camera) const;
  // Unit-depth ray (z = 1) through a pixel.
  Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const;
  Eigen::Vector2d centre() const { return {cx, cy}; }
};

// Where a camera is and how it is turned: world metres; the rotation's columns are its axes in OpenCV's convention.
struct CameraPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // columns: camera x (right), y (down), z (forward)
  Eigen::Vector3d to_camera(const Eigen::Vector3d& world) const { return rotation.transpose() * (world - position); }
  Eigen::Vector3d to_world(const Eigen::Vector3d& camera) const { return position + rotation * camera; }
};

// What the simulator knows about the target when it renders a frame.
struct GroundTruth {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();     // target centre in this camera's image
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // target centre in world coordinates, metres
  double depth = 0.0;                                  // along the optical axis, metres
  double angle = 0.0;                                  // rad between the optical axis and the target direction
  double radius_px = 0.0;                              // the target's apparent radius, pixels
  bool in_view = false;                                // in front of the camera and inside the image
};

struct Frame {
  double t = 0.0;  // seconds (simulation time in a scenario run)
  std::string camera;
  cv::Mat image;  // BGR, 8 bit, top row first
  Intrinsics K;
  std::optional<GroundTruth> truth;
  // Where the camera was at the frame as the head's joints report it (their readings through the head's
  // kinematics, in its model's frame): what a real head's encoders tell, not the simulator's truth. The loop
  // sets it in simulation; none on hardware or from a video (the joints are read only after the frame's processing
  // there), and a recorded frame keeps the one it had.
  std::optional<CameraPose> pose;
  // The truth's pixel when the target is in view (none otherwise, and none without a truth).
  std::optional<Eigen::Vector2d> truth_pixel() const {
    if (truth && truth->in_view) return truth->pixel;
    return std::nullopt;
  }
};

// A tracker's answer for one image.
struct Target {
  bool valid = false;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double confidence = 0.0;
  double size_px = 0.0;  // the apparent height of what it found (a face), where the tracker measures one; else 0
};

// A source of synchronised frames: simulated eyes, USB cameras, or a recorded video.
class Cameras {
 public:
  virtual ~Cameras() = default;
  virtual std::vector<std::string> names() const = 0;
  virtual std::vector<Frame> grab(double t) = 0;
};

}  // namespace gazelab
