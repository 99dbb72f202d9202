#pragma once
// The partitioned eye-then-neck controller of Kim, Lau & Triesch (eq. 6-8): per axis, a PD controller moves the
// fast eye onto the target and a second PD controller, fed by the eye's estimated deviation, brings the slow neck
// after it so the eye returns to centre. A linear predictor sits in front; dead zones suppress small corrections.
// The right eye follows the left (conjugate) plus a vergence term from binocular disparity.

#include <array>
#include <map>
#include <opencv2/video/tracking.hpp>
#include <optional>

#include "gazelab/control/gaze_controller.hpp"
#include "gazelab/core/delay_line.hpp"

namespace gazelab {

struct PdGains {
  double kp = 0.0;
  double kd = 0.0;
};

struct PartitionedOptions {
  // Table 2. Eye terms take the visual error in tracking-image pixels and give servo ticks per frame; neck terms
  // take the eye's estimated deviation in eye ticks and give neck ticks per frame.
  PdGains eye_horizontal{0.189, 0.1};
  PdGains neck_horizontal{0.0189, 0.1};
  PdGains eye_vertical{0.284, 0.15};
  PdGains neck_vertical{0.0474, 0.1};
  // Vergence: disparity in full-resolution pixels to right-eye ticks per frame.
  PdGains vergence{0.075, 0.1};
  size_t dominant_camera = 0;     // indices into the percept's cameras: the eye that leads ...
  size_t second_camera = 1;       // ... and the one that follows it (conjugate, vergence)
  int tracking_width = 160;       // the visual error is measured in pixels of this width
  int full_width = 640;           // the camera's full resolution, for the dead zone and vergence
  double dead_zone_px = 2.0;      // full-resolution pixels (F1)
  double dead_zone_ticks = 1.0;   // F2
  double vergence_gate_px = 3.0;  // vergence acts while the left error is within this (tracking pixels)
  bool predictor = true;
  bool neck = true;               // false: eyes only (the first step of the paper's tuning rule)
  bool neck_compensation = true;  // efference copy of the neck command counter-rotates the eyes
  enum class Binocular { vergence, both_eyes, none } binocular = Binocular::vergence;
  // Past the paper (the best preset): predictive pursuit. Per axis, a constant-velocity Kalman filter
  // (cv::KalmanFilter) follows the target's direction, the measured gaze (eye plus neck joint, as read with the
  // frame) plus the retinal error's angle; each eye is sent to where the filter puts the target lead_s ahead, less
  // the neck's command. It replaces eq. 6's PD on the error (and its linear predictor and dead zone F1) for the eyes;
  // the neck follows the eye's deviation by eq. 8 as before, and neck_compensation keeps the eye-plus-neck sum on the
  // aim as the neck moves (without it each frame's aim is off by that frame's neck move). In simulation the joints
  // are read at the frame's instant; on hardware they are read once the frame is processed, and a one-way servo
  // board reports its commands, so there the measured gaze is the commanded one.
  bool predictive = false;
  double lead_s = -1.0;           // how far ahead (s); below 0: the loop's latency plus half a frame
  double pursuit_accel = 5.0;     // rad/s^2: the Kalman filter's process noise, the target's angular acceleration
  double pursuit_noise_px = 0.5;  // the measurement's noise, tracking pixels of retinal error
  // Past the paper (the best preset), with predictive: between frames, on every physics step, each eye's command is
  // renewed, the frame's own advanced by the filter's rate for the time since it reached the joints, so each servo
  // takes the aim of the moment on its own slot of the line (every 22.5 ms on uc9) instead of a frame's step whose
  // start waits 0-22.5 ms for that slot. The frame's command reaches the joints `latency` after its frame, and renewals
  // start from it then. The loop renews on every physics step for the simulated drives only; on a serial board's rig
  // the controller is built without renewals, and a lead_s given for renewed commands aims half a frame further.
  bool renew = false;
  double latency = 0.0;       // s from a frame to its command (the scenario's; set by the loop)
  double frame_period = 0.0;  // s (set by the loop): renewals advance a command by at most 1.5 of them
};

class PartitionedController : public GazeController {
 public:
  // The joints per axis (0 pan, 1 tilt): the dominant eye's, the neck's and the second eye's.
  using Joints = std::array<std::array<JointName, 3>, 2>;
  // caps give each joint's tick size and limits; initial is the pose the loop starts from.
  PartitionedController(PartitionedOptions options, const std::vector<JointCapabilities>& caps,
                        const std::map<JointName, double>& initial, Joints joints);
  std::string name() const override { return "partitioned"; }
  std::vector<JointName> required_joints() const override;
  std::vector<JointCommand> update(const Percept& input) override;
  std::vector<JointCommand> between_frames(double t) override;

  // The eye's estimated deviation from centre (eq. 7), ticks, per axis (0 horizontal, 1 vertical).
  double eye_estimate(int axis) const { return axes_[axis].eye_ticks; }

 private:
  struct Axis {
    JointName eye, neck, right_eye;
    PdGains eye_gains, neck_gains;
    double eye_tick = 0, neck_tick = 0, right_tick = 0;  // rad per tick
    double eye_lo = 0, eye_hi = 0, neck_lo = 0, neck_hi = 0, right_lo = 0, right_hi = 0;
    double eye0 = 0, neck0 = 0, right0 = 0;     // initial angles
    double eye_ticks = 0;                       // x_eye (eq. 7)
    double neck_ticks = 0;                      // the neck's commanded deviation
    double right_ticks = 0;                     // both_eyes mode: the right eye's own estimate
    double vergence_ticks = 0;                  // vergence mode: the right eye's offset from conjugate
    std::optional<double> previous_left_error;  // the raw left error one frame back
    std::optional<double> last_error, last_raw, last_right_error, last_right_raw, last_disparity;
    std::array<cv::KalmanFilter, 2> pursuit;  // predictive: the target's direction seen by each eye, rad
    std::array<bool, 2> pursuing{false, false};
    std::array<double, 2> pursuit_t{0.0, 0.0};  // when each filter last took a measurement, s
  };
  // predictive: the eye's new deviation (ticks from eye0) for a retinal error (tracking pixels, none if lost).
  // focal: that camera's focal length along the axis, tracking pixels; t: the frame's time.
  std::optional<double> pursue(Axis& a, int eye, std::optional<double> error, double measured_gaze, double t,
                               double focal);
  double eye_step(Axis& a, std::optional<double> raw, std::optional<double>& last_raw,
                  std::optional<double>& last_error);

  PartitionedOptions options_;
  std::array<Axis, 2> axes_;
  // renew: each eye's frame command (rad), the filter's rate (rad/s) and its limits, from when the command reaches
  // the joints: the frames' on their way (a latency may span frames), and the one in force.
  struct Renewal {
    JointName joint;
    double command = 0, rate = 0, lo = 0, hi = 0;
  };
  struct Renewals {
    double due = 0;
    std::vector<Renewal> eyes;
  };
  DelayLine<Renewals> next_renewals_;
  std::optional<Renewals> renewals_;
};

}  // namespace gazelab
