#pragma once
// The Babybot's head control (Metta, Gasteratos & Sandini, Sec. 4.2), on any head with the joints it asks for:
//   - each eye's closed loop q̇ = -λ C s (eqs. 6-8), C its inverse image Jacobian learned by recursive least squares
//     from C = 0 while exploration noise η(0, σ) drives the eyes (eq. 9);
//   - saccades Δq = f(s) from a neural-gas map per eye (eq. 10), trained on (s at onset, the whole joint motion once
//     the error is zeroed), fired when the error exceeds a threshold or a target appears;
//   - the common eye tilt: the two eyes' tilt commands, averaged;
//   - the neck: pan from the eyes' pans (eq. 11), tilt from the eye tilt (eq. 14), each through a PD;
//   - a VOR: eye velocities counter-rotating the head's rotation as the gyro measures it, at the gyro's rate
//     (with the best preset's stall detection, fading out when the gyro stalls).
// Everything it learns is written as learned.json and can be loaded by a later run.
//
// Sign conventions (head.yaml's): positive pan turns a camera's view left, positive tilt up, for both eyes. Eq. 11
// zeroes q4 - q5 with each eye's pan signed inward (the right eye's left turn, the left eye's right turn): in these
// signs that is zeroing q_right + q_left, the eyes' mean pan, so the neck pan follows where the eyes look. Eq. 14's
// q̇2 = PD(q2 - q3) is stable only with q3 the eyes' tilt in the world (neck tilt plus eye tilt), where it reads
// q̇2 = PD(eye tilt): the neck tilts to where the eyes look. Both are implemented in that reading.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gazelab/control/gaze_controller.hpp"
#include "gazelab/control/sensorimotor_learning.hpp"
#include "gazelab/core/delay_line.hpp"

namespace gazelab {

struct SensorimotorOptions {
  double gain = 4.0;  // λ (1/s) of eq. 7; the paper gives none
  // Past the paper: add the target's own angular rate (estimated from q + C s, the target's direction in joint
  // space, frame to frame, plus the head's rotation from the gyro) to the closed loop, so pursuit does not lag by
  // (target rate) / λ. 0 switches it off; otherwise the estimate's smoothing per frame (0..1, 1 = no smoothing).
  double pursuit = 0.0;

  // Eq. 9: learn C from C = 0 while exploring.
  bool learn_jacobian = true;
  RlsOptions rls;
  ExplorationOptions exploration;  // sigma0 in rad/s
  // Learn only from steps whose retinal change is at least this (pixels): below it the tracker's own jitter is the
  // signal.
  double min_change_px = 0.5;
  // The first stage ends with its exploration: once σ falls below this (rad/s), C is no longer learned. Pairs taken
  // later are dominated by the closed loop and by targets that move on their own, which bias C towards 0.
  double learn_until_sigma = 0.035;

  // Eq. 10: saccades.
  bool saccades = true;                // fire saccades from the map once it has been trained
  bool learn_saccades = true;          // train the map on each foveation
  double saccade_threshold_px = 20.0;  // catch-up saccade above this retinal error (the paper: fixed, empirical)
  double foveated_px = 3.0;            // the error counted as zeroed for a training pair
  int map_min_samples = 40;            // the map fires only after this many pairs
  // Past the paper: a training pair's motion includes the error still left when it counts as zeroed (the
  // foveated_px or fewer pixels), through C, so the map learns the whole motion, not all but the last pixels.
  bool map_residual = false;
  int max_trial_steps = 75;        // a trial not foveated in this many steps (3 s at 25 Hz) is dropped
  double saccade_step_gain = 0.8;  // per frame, this share of the remaining saccade is commanded as a rate
  int saccade_steps = 3;           // a saccade ends after this many frames (ballistic: 2 more, as a cap)
  // Past the paper: run each saccade on a braking curve renewed at the gyro's rate from the encoders (read with
  // each gyro sample) instead of one rate per frame; saccade_accel (rad/s^2) is the acceleration it plans with,
  // kept below the drives' own so that they follow the plan.
  bool ballistic_saccades = false;
  double saccade_accel = 4000.0 * 3.141592653589793 / 180.0;  // below every eye drive's limit: they follow it
  // Past the paper: each frame of a saccade aims it again from that frame's error: at q + f(s) through the map
  // while the error is above the saccade threshold (where the map was trained), at q - C s below it (where C was).
  // The onset's error is read in the periphery, where a log-polar cell spans several pixels (0.7 deg of noise per
  // axis in the map's input on the Babybot, whatever the map); each frame on reads it nearer the fovea.
  bool retarget_saccades = false;
  // Our execution where the paper is silent: each frame's rate covers the saccade's remaining motion counted from
  // where the eye will be when that rate reaches the joints (the encoders' reading plus the rate in flight over the
  // loop's latency). Without it, per-frame rates computed from the encoders alone are applied a latency late and
  // carry the eye past its goal.
  bool saccade_lead = false;
  // The loop's dead time (s): a frame's decision reaches the joints this long after its frame, and the gyro's
  // renewals in between act on the decision that has arrived (the scenario's latency, not a key of its own).
  double latency = 0.0;
  NeuralGasOptions map;

  // Eqs. 11 and 14: the neck follows the eyes.
  bool neck = false;
  Eigen::Vector2d neck_pan_pd{2.0, 0.0};  // [kp 1/s, kd s] (the paper gives none)
  Eigen::Vector2d neck_tilt_pd{2.0, 0.0};
  // The paper's third phase: the neck moves only once each eye's saccade map holds this many pairs (the eye loops
  // work); before, it holds still and C may be learned. 0: the neck moves from the start.
  int neck_after_map_samples = 0;
  // Eq. 13: while a saccade is under way, eqs. 11 and 14 read each eye's predicted position (q + the map's Δq, its
  // goal) instead of where it is: the neck starts towards where the eyes will be.
  bool neck_predicted = false;
  // Eq. 12: the neck's own inverse model, Δq1 = f(pred q4, pred q5), a neural gas from the eyes' predicted pans to
  // the neck pan's whole motion, trained on each gaze shift once the eyes are centred in their orbits (the mean
  // pan within neck_centred_deg; the pair's motion adds that mean pan, what eq. 11 has left to turn) and fired, once it
  // holds neck_map_min_samples pairs, at each dominant saccade.
  bool neck_map = false;
  bool learn_neck_map = true;
  int neck_map_min_samples = 20;
  double neck_centred = 1.0 * 3.141592653589793 / 180.0;  // rad
  int neck_max_trial_steps = 75;
  NeuralGasOptions neck_map_options{.units = 12, .anneal_samples = 200};

  // The VOR from the gyro.
  bool vor = false;
  double vor_from = 0.0;  // s: the VOR acts from then on (a run can show the eyes without it first)
  VorOptions vor_options;

  bool second_eye = true;     // drive a second camera's pan as well (its own C and map); else only the dominant eye
  std::string load;           // a learned.json to start from (empty: learn from nothing)
  bool load_neck_map = true;  // false: load the eyes' learned state only, and the neck's map starts empty
};

class SensorimotorController : public GazeController {
 public:
  struct Joints {
    JointName pan, tilt;                   // the dominant camera's
    JointName second_pan;                  // empty: none
    JointName neck_pan, neck_tilt;         // empty: none
    std::string second_prefix = "second";  // the second camera's log prefix (head.yaml's), for its diagnostics
  };
  // cameras: the dominant's and (when second_pan) the second camera's index; gyro_axes: each joint's axis in the
  // gyro's frame (head.yaml's sensors), for the VOR.
  SensorimotorController(const SensorimotorOptions& options, const Joints& joints, std::array<size_t, 2> cameras,
                         std::map<JointName, Eigen::Vector3d> gyro_axes, std::map<JointName, double> max_velocity);

  std::string name() const override { return "sensorimotor"; }
  std::vector<JointName> required_joints() const override;
  std::vector<JointCommand> update(const Percept& p) override;
  std::vector<JointCommand> on_gyro(double t, const Eigen::Vector3d& omega,
                                    const std::vector<JointState>& joints) override;
  std::vector<std::string> diagnostic_names() const override;
  std::vector<double> diagnostics() const override;
  std::vector<LearnedJacobian> learned_jacobians() const override;
  std::string learned_state() const override;

 private:
  // One eye's loop: its pan and the common tilt, its learned C and map, its current trial.
  struct Eye {
    size_t camera = 0;
    JointName pan;
    InverseJacobianRls rls{2, 2};
    NeuralGas map{2, 2};
    std::optional<Eigen::Vector2d> last_s, last_q;
    bool had_target = false;
    // A trial: from an error above threshold (or a new target) to the error zeroed.
    bool in_trial = false;
    int trial_steps = 0;
    Eigen::Vector2d s0 = Eigen::Vector2d::Zero(), q0 = Eigen::Vector2d::Zero();
    Eigen::Vector2d neck0 = Eigen::Vector2d::Zero();  // the neck's (pan, tilt) at the onset
    int saccade_left = 0;                             // frames of saccade still to command
    bool landing = false;  // the saccade's last frame was commanded: the next frame shows where it landed
    // The saccade's goal for the gaze: the eye's (pan, tilt) plus the neck's. The eye's goal in the head is this less
    // the neck's pose at each moment, so a neck that turns during the saccade does not carry the gaze past its goal
    // (without a neck, the eye's own goal).
    Eigen::Vector2d goal = Eigen::Vector2d::Zero();
    Eigen::Vector2d rate = Eigen::Vector2d::Zero();  // rad/s for (pan, tilt), this frame
    std::optional<Eigen::Vector2d> last_direction;   // q + C s at the previous frame (pursuit)
    double tick_t = 0.0;                             // a ballistic saccade's last renewal
    Eigen::Vector2d target_rate = Eigen::Vector2d::Zero();
    int pursuit_wait = 0;  // frames before pursuit estimates again
    bool valid = false;
    // The retinal slip this frame (rad/s, pan and tilt, in the joints' sense): C (s - s_prev) / dt, the gaze's rate
    // in space less the target's (see teach_vor); none across a jump, a saccade or a lost target.
    std::optional<Eigen::Vector2d> slip;
    bool arrived = false;  // the gyro's renewals have brought it to rest on the goal they were given
    // Events of this frame, for the log (nan when none).
    double landing_deg = std::nan(""), foveate_steps = std::nan(""), onset = 0.0;
  };
  // The neck's gaze shift (eq. 12): from a dominant saccade's onset to the eyes centred in their orbits.
  struct NeckTrial {
    bool active = false;
    int steps = 0;
    Eigen::Vector2d x = Eigen::Vector2d::Zero();  // the eyes' predicted pans at onset
    double q0 = 0.0;                              // the neck pan then
    bool saccade = false;                         // the map's motion under way
    double goal = 0.0;
  };
  // q, v: the eye's pan and the common tilt as the encoders read them.
  void run_eye(Eye& eye, const Percept& p, const Eigen::Vector2d& q, const Eigen::Vector2d& v, bool learn_now,
               const Eigen::Vector2d& head_rate);
  std::vector<JointCommand> commands(double t);
  void teach_vor(double t);  // each eye's slip to the VOR of its axes (learn_gain)
  // q, v: the eye's pan and tilt as its encoders read them now.
  Eigen::Vector2d ballistic(Eye& eye, const Eigen::Vector2d& goal, double t, const Eigen::Vector2d& q,
                            const Eigen::Vector2d& v);
  // What a frame decided, as the joints get it once the loop's latency has passed: each eye's rate, or the goal
  // of its ballistic saccade; the exploration and the neck's rates. The gyro's renewals between frames act on the
  // decision that has arrived, not on the one still on its way.
  struct Decision {
    std::vector<Eigen::Vector2d> rates;
    std::vector<std::optional<Eigen::Vector2d>> goals;  // a ballistic saccade's
    std::vector<bool> valid;
    Eigen::Vector3d eta = Eigen::Vector3d::Zero();
    double neck_pan = 0.0, neck_tilt = 0.0;
  };
  Decision decision() const;                 // this frame's
  void promote(double t);                    // the decisions that have arrived by t
  void arrive(const Decision& d, double t);  // d reaches the joints at t
  struct Rates {
    double pan = 0.0, tilt = 0.0, second = 0.0;  // the dominant eye's pan, the common tilt, the second eye's pan
  };
  Rates combined(const Decision& d) const;          // its eye rates as the joints get them
  void combine(const Decision& d);                  // its rates into the joints' rates
  Eigen::Vector2d in_flight(const Eye& eye) const;  // the (pan, tilt) rates reaching this eye's joints now
  void load(const std::string& file);

  SensorimotorOptions o_;
  Joints joints_;
  std::vector<Eye> eyes_;
  ExplorationNoise noise_;
  std::map<JointName, Eigen::Vector3d> axes_;
  std::map<JointName, double> vmax_;
  std::map<JointName, Vor> vor_;
  PdOnDifference neck_pan_pd_, neck_tilt_pd_;
  double neck_pan_rate_ = 0.0, neck_tilt_rate_ = 0.0;
  double tilt_rate_ = 0.0, pan_rate_ = 0.0, second_rate_ = 0.0;
  double sigma_ = 0.0;
  bool jacobian_done_ = false;
  void run_neck(const Percept& p, const std::vector<Eigen::Vector2d>& predicted);
  NeuralGas neck_gas_{2, 1};
  NeckTrial neck_trial_;
  bool neck_active_ = false;                          // the third phase has begun
  Eigen::Vector2d neck_q_ = Eigen::Vector2d::Zero();  // the neck's (pan, tilt) this frame (zero without one)
  double neck_onset_ = 0.0;
  Eigen::Vector3d eta_ = Eigen::Vector3d::Zero();  // this frame's exploration
  DelayLine<Decision> on_the_way_;                 // decisions sent, each due when it arrives
  std::optional<Decision> arrived_;                // the last one that has
};

}  // namespace gazelab
