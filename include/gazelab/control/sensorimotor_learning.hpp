#pragma once
// The learning parts of Babybot's head control (Metta, Gasteratos & Sandini), kept apart from any head: they see
// vectors of retinal errors and joint motions, never joint names or a simulator.
//
//   InverseJacobianRls  eqs. 6-8: the inverse image Jacobian C (q̇ = -λ C s), learned by recursive least squares
//   ExplorationNoise    eq. 9: the uniform exploration noise η(0, σ) added to q̇ while C is learned, σ decaying to 0
//   NeuralGas           eq. 10: the saccade map Δq = f(s), a neural gas (Martinetz & Schulten)
//   Vor                 the vestibulo-ocular reflex: eye velocity = -g ω from the gyro, fading out when it stalls
//   PdOnDifference      eqs. 11 and 14: neck velocity from a difference of eye positions
//
// Units are the caller's: s in whatever the tracker reports (pixels, radians), q in radians. Every option says
// which unit it is in.

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <utility>
#include <vector>

#include "gazelab/core/rng.hpp"

namespace gazelab {

// ---------------------------------------------------------------------------------------------------------------------
// Inverse image Jacobian by recursive least squares. Each control step gives a pair (Δs, Δq): the change of the
// retinal error and the joint motion over that step. Two ways to fit it:
//   forward (the paper's: "the displacement of the object as a function of the displacement of the joint position"):
//     Δs ≈ J Δq, J = ∂s/∂q fitted row by row on the regressor Δq (one n_q x n_q covariance P for all rows), and
//     C = J⁻¹ (eq. 8; the pseudo-inverse for n_q != n_s). Δq comes from the encoders, nearly noise-free; the
//     tracker's noise sits in Δs, the fitted variable, where least squares leaves J unbiased.
//   inverse: Δq ≈ C Δs, C fitted directly on the regressor Δs (one n_s x n_s covariance). The tracker's noise then
//     sits in the regressor, and least squares shrinks C towards 0 by the share of Δs's variance that is noise
//     (errors in variables): the smaller the exploration's steps, the more.
//
// The pairs are only clean while the target is still (the paper's hypothesis): a moving target adds its own Δs.
struct RlsOptions {
  // Initial covariance P = p0 I: the inverse of the prior's weight on a zero estimate. Keep it large next to
  // 1/|regressor|² (in its units) so the prior fades after a few samples; 1e6 suits pixels and radians alike.
  double p0 = 1e6;
  // Forgetting factor in (0, 1]: a sample k steps old weighs lambda_f^k. 1.0 forgets nothing (the plain least-squares
  // fit of every sample so far); below 1 the estimate follows a plant that changes (memory about 1 / (1 - lambda_f)
  // samples) at the price of noisier estimates. Only accepted samples age the others.
  double lambda_f = 1.0;
  // Pairs with |Δs| below this (units of s) are skipped: they carry no information about C and, with lambda_f < 1,
  // would inflate P while the eye is still.
  double min_excitation = 1e-9;
  enum class Fit { forward, inverse } fit = Fit::forward;
};

class InverseJacobianRls {
 public:
  // n_q joints, n_s retinal coordinates. C starts at 0, as in the paper (forward: J = 0, whose inverse is taken as 0).
  InverseJacobianRls(int n_q, int n_s, RlsOptions options = {});
  // One step's pair; returns false (and learns nothing) when |Δs| < min_excitation or either is not finite.
  bool update(const Eigen::VectorXd& ds, const Eigen::VectorXd& dq);
  const Eigen::MatrixXd& C() const { return C_; }  // n_q x n_s
  // forward: the fitted J (n_s x n_q); inverse: none fitted, the empty matrix.
  const Eigen::MatrixXd& J() const { return J_; }
  const Eigen::MatrixXd& P() const { return P_; }  // the regressor's covariance: forward n_q x n_q, inverse n_s x n_s
  int samples() const { return samples_; }         // accepted pairs
  // ||C - truth||_F / ||truth||_F: 1.0 for C = 0.
  double relative_error(const Eigen::MatrixXd& truth) const;
  const RlsOptions& options() const { return options_; }

  // The options, C (and J), P and the sample count: from_json(to_json()) continues learning where this one stands.
  // A file without "fit" was written before the forward fit existed: inverse.
  nlohmann::json to_json() const;
  static InverseJacobianRls from_json(const nlohmann::json& j);  // std::invalid_argument on inconsistent shapes

 private:
  void invert();  // C from J (forward)

  RlsOptions options_;
  Eigen::MatrixXd C_, J_, P_;
  int samples_ = 0;
};

// ---------------------------------------------------------------------------------------------------------------------
// Eq. 9's η(0, σ): zero-mean uniform noise of standard deviation σ per joint, uniform on [-√3 σ, √3 σ]. The paper only
// asks σ to reach 0 "over a reasonable period of time"; the schedule here is exponential in control steps (the paper
// counts its learning in 40 ms steps): σ(k) = max(floor, sigma0 · 2^(-k / half_life)), k = the draws made so far.
struct ExplorationOptions {
  double sigma0 = 0.5;     // units of q̇ (rad/s): σ at the first step
  double half_life = 50;   // control steps for σ to halve (50 steps = 2 s at 25 Hz); <= 0: σ stays sigma0
  double floor = 0.0;      // σ never drops below this (0: exploration ends)
  std::uint64_t seed = 1;  // with the stream "exploration" in gazelab's Rng
};

class ExplorationNoise {
 public:
  ExplorationNoise(int dims, ExplorationOptions options = {});
  // σ for the next draw.
  double sigma() const;
  // One draw per control step: a dims-vector with the current σ, then the step count advances. The same number of
  // random values is drawn whatever σ is, so changing sigma0 does not shift the stream.
  Eigen::VectorXd next();
  int steps() const { return steps_; }

 private:
  int dims_;
  ExplorationOptions options_;
  Rng rng_;
  int steps_ = 0;
};

// ---------------------------------------------------------------------------------------------------------------------
// Neural gas (Martinetz & Schulten) as a map from x (n_in: the retinal error at saccade onset) to y (n_out: the total
// joint motion once the target is foveated). Each unit holds a centre w_i, an output y_i and, with local_linear, a
// Jacobian A_i: the unit's prediction at x is y_i + A_i (x - w_i).
//
// Training, per sample (x, y): rank the units by |x - w_i| (k_i = 0 for the nearest), h_i = exp(-k_i / λ(t)),
//   w_i += ε(t) h_i (x - w_i)
//   y_i += ε(t) h_i (y - ŷ_i(x))
//   A_i += ε(t) h_i (y - ŷ_i(x)) (x - w_i)ᵀ / (|x - w_i|² + δ)   (normalised least mean squares: stable whatever the
//                                                                   scale of x; δ = 1e-12 · (1 + |x|²))
// with ε and λ annealed as Martinetz's p(t) = p_i (p_f / p_i)^(t / t_max), t_max = anneal_samples, and held at the
// final value after. The first `units` samples place the units (w_i = x, y_i = y, A_i = 0); an untrained gas
// predicts 0.
struct NeuralGasOptions {
  int units = 50;
  double epsilon_initial = 0.5, epsilon_final = 0.005;  // learning rate
  double lambda_initial = 10.0, lambda_final = 0.01;    // neighbourhood range, in ranks
  int anneal_samples = 2000;                            // t_max
  bool local_linear = true;                             // false: each unit outputs a constant y_i
  // winner: the nearest unit's prediction; soft: the predictions weighed by exp(-k_i / soft_lambda), k_i the rank.
  enum class Prediction { winner, soft } prediction = Prediction::winner;
  double soft_lambda = 1.0;
  int recent_capacity = 300;  // the most recent training pairs kept for plotting (Fig. 9 shows 300)
};

class NeuralGas {
 public:
  struct Unit {
    Eigen::VectorXd centre;    // n_in
    Eigen::VectorXd output;    // n_out
    Eigen::MatrixXd jacobian;  // n_out x n_in (zero without local_linear)
  };
  struct Sample {
    Eigen::VectorXd x, y;
  };

  NeuralGas(int n_in, int n_out, NeuralGasOptions options = {});
  void train(const Eigen::VectorXd& x, const Eigen::VectorXd& y);
  Eigen::VectorXd predict(const Eigen::VectorXd& x) const;
  const std::vector<Unit>& units() const { return units_; }  // fewer than options.units until that many samples
  long samples() const { return samples_; }
  const std::deque<Sample>& recent() const { return recent_; }  // oldest first
  // The annealed parameters for the next training sample.
  double epsilon() const;
  double lambda() const;
  const NeuralGasOptions& options() const { return options_; }

  // Options, units, sample count and the recent samples; doubles survive dump/parse exactly, so from_json(to_json())
  // predicts bit for bit the same and trains on the same schedule.
  nlohmann::json to_json() const;
  static NeuralGas from_json(const nlohmann::json& j);  // std::invalid_argument on inconsistent shapes

 private:
  double annealed(double initial, double final) const;
  std::vector<int> ranks(const Eigen::VectorXd& x) const;  // rank of each unit, 0 = nearest
  Eigen::VectorXd unit_prediction(const Unit& u, const Eigen::VectorXd& x) const;

  int n_in_, n_out_;
  NeuralGasOptions options_;
  std::vector<Unit> units_;
  long samples_ = 0;
  std::deque<Sample> recent_;
};

// ---------------------------------------------------------------------------------------------------------------------
// Vestibulo-ocular reflex for one eye axis: eye velocity command = -g ω · weight, ω the head's angular velocity
// (rad/s) about that axis (the caller projects the gyro's vector: project()), g the gain.
//
// It runs at the gyro's rate: on_gyro() per gyro sample, command() whenever the eye loop wants one (it holds the
// latest sample). A gyro that stalls - no new sample for `timeout` seconds, or the same value bit for bit in
// freeze_samples consecutive samples - makes the output fade to 0 with time constant `fade` instead of holding a
// stale velocity; once samples are fresh again it fades back in with time constant fade_in. The fade is what keeps
// a frozen IMU from driving the eyes into a limit or an oscillation. The fade is exact in time (the timeout's
// deadline splits an interval), so it does not depend on how often command() is called. A non-finite sample is
// dropped (it counts as no sample). The reflex starts faded out and fades in from the first sample.
//
// A quantised gyro can repeat its value at rest: set freeze_samples above the longest such run (the fade-in then
// costs the first fade_in seconds of the next movement), or 0 to judge by timeout alone.
//
// Gain learning (learn_gain): the retinal slip is the gaze's angular velocity in space about the same axis and with
// the same sign as ω (head plus eye velocity; the image moves the other way): with eye velocity -g ω it is
// (1 - g) ω, so ġ = learning_rate · slip · ω drives g to 1 (slip and ω agree in sign while g < 1). on_slip() applies
// it per slip measurement, scaled by the time since the previous one (at most 0.1 s), and only while the gyro is not
// stalled and weight() >= 0.95 (a partly faded output would teach g to make up for the fade); g stays in
// [gain_min, gain_max]. The slip must be measured at (or brought to) the time of the call: a slip delayed by the
// vision pipeline correlates with an older ω.
struct VorOptions {
  double gain = 1.0;  // g: 1 cancels the head's rotation
  bool learn_gain = false;
  double learning_rate = 2.0;  // s/rad²: ġ = rate · slip · ω (g's time constant 1 / (rate · mean ω²))
  double gain_min = 0.0, gain_max = 2.0;  // learned g stays here
  double timeout = 0.04;                  // s without a new sample: stalled (iCub's IMU timeout). inf: never
  int freeze_samples = 5;                 // this many bit-identical samples in a row: stalled. 0: never, else >= 2
  double fade = 0.1, fade_in = 0.1;       // s, time constants of the fade out and back in
};

class Vor {
 public:
  explicit Vor(VorOptions options = {});
  // ω about this axis: the gyro's vector (head frame, rad/s) on a unit eye axis in the same frame.
  static double project(const Eigen::Vector3d& omega, const Eigen::Vector3d& axis) { return omega.dot(axis); }
  // One gyro sample taken at time t (s); t must not go backwards (an older sample is ignored).
  void on_gyro(double t, double omega);
  // Eye velocity command (rad/s) at time t >= the latest sample's.
  double command(double t);
  // One retinal-slip measurement at time t (rad/s, sign as above); adapts g when learn_gain is on.
  void on_slip(double t, double slip);
  bool stalled() const { return stalled_; }  // as of the latest on_gyro/command/on_slip call
  double weight() const { return weight_; }  // the fade factor, 0..1, as of that call
  double gain() const { return gain_; }
  void set_gain(double g) { gain_ = std::clamp(g, options_.gain_min, options_.gain_max); }
  const VorOptions& options() const { return options_; }

 private:
  void advance(double t);  // moves the fade to time t

  VorOptions options_;
  double gain_;
  bool have_sample_ = false;
  double last_t_ = 0.0, omega_ = 0.0;                        // the latest sample
  int repeats_ = 0;                                          // consecutive samples equal to the one before
  bool stalled_ = true;                                      // no sample yet
  double weight_ = 0.0;                                      // starts faded out: no sample yet
  double clock_ = -std::numeric_limits<double>::infinity();  // when weight_ was last brought up to date
  double last_slip_t_ = std::numeric_limits<double>::quiet_NaN();
};

// ---------------------------------------------------------------------------------------------------------------------
// A PD on a difference of two positions, for eqs. 11 and 14: q̇_neck = kp e + kd ė with e = a - b (eq. 11: the two
// eye pans, each signed inward; eq. 14: the eye tilt and neck tilt, as the caller's sign conventions demand) and ė
// the finite difference over the step dt. The first update, and any with dt <= 0, has no derivative term.
class PdOnDifference {
 public:
  PdOnDifference(double kp, double kd) : kp_(kp), kd_(kd) {}
  double update(double a, double b, double dt);
  void reset() { have_previous_ = false; }

 private:
  double kp_, kd_;
  bool have_previous_ = false;
  double previous_ = 0.0;
};

}  // namespace gazelab
