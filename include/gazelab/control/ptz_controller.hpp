#pragma once
// The PTZ paper's camera control (Sec. III): two cameras that pan and tilt on their own aim at a target point in
// 3-D, triangulated from both images (eqs. 3-6, or the general form for cameras that are not parallel), with a
// proportional law on the error between a reference on the dominant camera's principal ray and the point (eq. 7),
// acting once a frame; optionally each camera's zoom keeps the face at a set fraction of the image height.
// It works in radians through the head's kinematics, so it runs on any head with two cameras that each pan and tilt.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/control/gaze_controller.hpp"

namespace gazelab {

struct PtzOptions {
  double kc = 0.5;  // the P gain
  // What the law's output is:
  //   plant_input: u = Kc e, the identified plant's input (the paper's loop: type 0, settles short);
  //   increment: u = q + Kc e, a move by Kc of the error from where the camera is (a position-servo camera);
  //   absolute: u = (q + e) / G(0), the target's direction itself, scaled by the plant's DC gain (no loop gain
  //   around the dead time: stable at any L, the camera's own dynamics settle it);
  //   automatic: plant_input around an identified plant, increment on a camera that takes positions.
  enum class Law { automatic, plant_input, increment, absolute } law = Law::automatic;
  double dc_gain = 0.0;  // G(0) for the absolute law; 0: the head's actuator model's (1 for a position servo)
  // The 3-D point: eqs. 3-6 on the raw pixels (parallel: the cameras taken as parallel, wrong once they turn),
  // eqs. 3-6 after rectifying both images by the cameras' actual rotations (the paper's "stereo image
  // rectification"), or the midpoint of the two rays at the cameras' actual poses (general).
  enum class Triangulation { parallel, rectified, general } triangulation = Triangulation::rectified;
  bool monocular_fallback = false;  // a camera that sees the target alone aims by its own pixel
  double predict_s = 0.0;           // extrapolate the target's direction by its rate over this horizon (s)
  double speed_deg_s = 0.0;         // > 0: moves at this speed (position_speed commands, a VISCA camera's)
  std::array<double, 2> pan_range_deg{-40.0, 60.0};  // the experiment's ranges (the paper's Sec. IV)
  std::array<double, 2> tilt_range_deg{-10.0, 45.0};
  bool zoom_hold = false;       // each camera's zoom keeps the face at face_fraction of the image height
  double face_fraction = 0.25;  // of the image height
  double zoom_gain = 0.25;      // share of the log size error closed per frame (an integral law behind the
                                // latency and the zoom drive: 0.3 and more ring)
  double zoom_dead_band = 0.1;  // relative size error left alone
  // Where each frame's zoom correction starts from: the zoom last commanded (an integral law: while the zoom drive
  // slews, the commands run ahead of it, and a tracker that sees the face on every frame winds them up into a ring)
  // or the zoom the camera reports (a move by zoom_gain of the error from where it is, as the increment law does for
  // pan and tilt).
  bool zoom_from_position = false;
  std::array<double, 2> zoom_range{0.0, 1.0};
  // Through a run of the tracker's misses each camera's last pan and tilt command is sent again every frame until
  // it is this old (s): the paper's loop, whose hold keeps u until the next measurement. After it (real loss), or
  // at 0, nothing is sent, and the safety layer stops the drive once commands are stale (the rig's stale_after_ms).
  double hold_s = 1.0;
};

// The stability interval of the loop, as computed for the scenario's plant and latency (nan where not known).
struct PtzStability {
  double lower = 0.0, upper = 0.0;                  // continuous-time (the paper's, corrected)
  double lower_sampled = 0.0, upper_sampled = 0.0;  // the law acting once a frame through a hold
};

class PtzController : public GazeController {
 public:
  using Poses = std::function<std::vector<CameraPose>(const std::vector<JointState>&)>;
  struct Camera {
    size_t index = 0;    // in the percept's cameras
    std::string prefix;  // for the log
    JointName pan, tilt;
    std::optional<JointName> zoom;
    double zoom_ratio = 1.0;  // magnification tele / wide
    double image_height = 480;
  };
  // cameras: the dominant (reference) one first, then the second. poses: the head's camera poses for joint angles;
  // rig: the reference camera's pose at rest (the frame the log reports points in).
  PtzController(PtzOptions options, std::vector<Camera> cameras, Poses poses, CameraPose rig, double dc_gain,
                PtzStability stability);
  std::string name() const override { return "ptz"; }
  std::vector<JointName> required_joints() const override;
  std::vector<JointCommand> update(const Percept& input) override;
  std::vector<std::string> diagnostic_names() const override;
  std::vector<double> diagnostics() const override { return diagnostics_; }

 private:
  PtzOptions options_;
  std::vector<Camera> cameras_;
  Poses poses_;
  CameraPose rig_;
  double dc_gain_;
  PtzStability stability_;
  std::vector<std::optional<std::array<double, 2>>> last_direction_;  // per camera, the target's (pan, tilt)
  std::vector<double> zoom_;                                          // per camera, the zoom last commanded
  std::vector<std::vector<JointCommand>> last_;                       // per camera, its last pan and tilt command
  std::vector<double> commanded_at_;                                  // per camera, s: when it was made
  std::vector<double> diagnostics_;
};

}  // namespace gazelab
