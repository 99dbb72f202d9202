// The learning parts of Babybot's head control on known plants: the inverse Jacobian learned in closed loop with
// decaying exploration (eq. 9), the saccade map's neural gas, the VOR's fade when the gyro stalls and its gain
// learning, the PD of eqs. 11 and 14. Each behaviour has a twin with the part switched off that fails the same check.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <vector>

#include "gazelab/control/sensorimotor_controller.hpp"
#include "gazelab/control/sensorimotor_learning.hpp"
#include "gazelab/core/rng.hpp"
#include "test_support.hpp"

namespace gazelab {
namespace {

constexpr double kStep = 0.04;  // s: the paper's 25 Hz control step

// ---------------------------------------------------------------------------------------------------------------------
// Inverse Jacobian

// A retinal error s(q) for a still target, measured with pixel noise.
struct Plant {
  std::function<Eigen::Vector2d(const Eigen::Vector2d&)> s;
  Eigen::Matrix2d jacobian_at_target;  // ∂s/∂q where s = 0
};

// s = J (q - q*): pixels from radians, J well conditioned but not diagonal.
Plant linear_plant() {
  Eigen::Matrix2d J;
  J << 320.0, 60.0, -45.0, 280.0;
  const Eigen::Vector2d target(0.12, -0.08);
  return {[J, target](const Eigen::Vector2d& q) -> Eigen::Vector2d { return J * (q - target); }, J};
}

// s = f tan(M (q - q*)) per coordinate: a pinhole's tangent after a coupled pan-tilt.
Plant tangent_plant() {
  Eigen::Matrix2d M;
  M << 1.0, 0.25, -0.2, 1.0;
  const double f = 300.0;
  const Eigen::Vector2d target(0.12, -0.08);
  return {[M, f, target](const Eigen::Vector2d& q) -> Eigen::Vector2d {
            const Eigen::Vector2d u = M * (q - target);
            return f * Eigen::Vector2d(std::tan(u.x()), std::tan(u.y()));
          },
          f* M};
}

struct LoopResult {
  std::vector<double> error;  // relative_error after each step; error[0] before any
  Eigen::MatrixXd C;
  int samples = 0;
};

// Eq. 9 in closed loop: q̇ = -λ C s + η(0, σ), one RLS pair per 40 ms step; the tracker's noise pixel_sd (px) per
// coordinate.
LoopResult learn_in_closed_loop(const Plant& plant, double sigma0, int steps, RlsOptions rls_options = {},
                                double pixel_sd = 0.1) {
  const Eigen::Matrix2d truth = plant.jacobian_at_target.inverse();
  InverseJacobianRls rls(2, 2, rls_options);
  ExplorationNoise noise(2, {.sigma0 = sigma0, .half_life = 50, .floor = 0.0, .seed = 7});
  Rng pixel_noise(11, "pixels");
  const auto measure = [&](const Eigen::Vector2d& q) -> Eigen::Vector2d {
    return plant.s(q) + Eigen::Vector2d(pixel_noise.normal(0, pixel_sd), pixel_noise.normal(0, pixel_sd));
  };
  const double lambda = 5.0;  // 1/s
  Eigen::Vector2d q(0.3, 0.1);
  Eigen::Vector2d s = measure(q);
  LoopResult out;
  out.error.push_back(rls.relative_error(truth));
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector2d qdot = -lambda * rls.C() * s + noise.next();
    const Eigen::Vector2d q_next = q + kStep * qdot;
    const Eigen::Vector2d s_next = measure(q_next);
    rls.update(s_next - s, q_next - q);
    q = q_next;
    s = s_next;
    out.error.push_back(rls.relative_error(truth));
  }
  out.C = rls.C();
  out.samples = rls.samples();
  return out;
}

TEST(SensorimotorRls, ClosedLoopWithExplorationConverges) {
  const LoopResult r = learn_in_closed_loop(linear_plant(), 0.5, 200);
  EXPECT_DOUBLE_EQ(r.error[0], 1.0);  // C starts at 0
  EXPECT_LT(r.error[10], 0.3);        // Fig. 8: stable after about ten steps
  EXPECT_LT(r.error[200], 0.1);       // precise after about 200
  RecordProperty("error_10", std::to_string(r.error[10]));
  RecordProperty("error_200", std::to_string(r.error[200]));
}

// The paper's direction: J fitted on the encoders' Δq, C = J⁻¹. With the tracker's noise of a log-polar centroid
// (1 px a coordinate) in Δs and exploration decaying to steps of a few pixels, J stays unbiased: Fig. 8's
// "precise after about 200 steps".
TEST(SensorimotorRls, FittedForwardCIsPreciseUnderTrackerNoise) {
  const LoopResult r = learn_in_closed_loop(linear_plant(), 0.5, 200, {.fit = RlsOptions::Fit::forward}, 1.0);
  EXPECT_LT(r.error[10], 0.3);
  EXPECT_LT(r.error[200], 0.1);
  RecordProperty("error_200", std::to_string(r.error[200]));
}

// The twin: C regressed directly on the noisy Δs (errors in variables) is shrunk towards 0 by the noise's share of
// Δs, more as the exploration's steps shrink.
TEST(SensorimotorRls, FittedInverseCIsShrunkByTrackerNoise) {
  const LoopResult r = learn_in_closed_loop(linear_plant(), 0.5, 200, {.fit = RlsOptions::Fit::inverse}, 1.0);
  EXPECT_FALSE(r.error[200] < 0.1);
  RecordProperty("error_200", std::to_string(r.error[200]));
}

TEST(SensorimotorRls, TheForwardFitRoundTripsThroughJson) {
  InverseJacobianRls a(2, 2, {.fit = RlsOptions::Fit::forward});
  a.update(Eigen::Vector2d(30.0, -10.0), Eigen::Vector2d(0.1, 0.0));
  a.update(Eigen::Vector2d(5.0, 20.0), Eigen::Vector2d(0.0, 0.1));
  const InverseJacobianRls b = InverseJacobianRls::from_json(nlohmann::json::parse(a.to_json().dump()));
  EXPECT_EQ(b.options().fit, RlsOptions::Fit::forward);
  EXPECT_TRUE(b.J().isApprox(a.J()));
  EXPECT_TRUE(b.C().isApprox(a.C()));
  EXPECT_TRUE(b.C().isApprox(a.J().inverse(), 1e-9));  // C = J⁻¹ (eq. 8)
  EXPECT_NEAR(b.J()(0, 0), 300.0, 0.1);                // Δs / Δq of the first pair (the prior's weight: 1e-4)
}

TEST(SensorimotorRls, WithoutExplorationTheEstimateNeverMoves) {
  const LoopResult r = learn_in_closed_loop(linear_plant(), 0.0, 200);
  EXPECT_TRUE(r.C.isZero(0.0));  // C = 0 commands nothing, so every Δq is 0 and C stays 0
  EXPECT_DOUBLE_EQ(r.error[200], 1.0);
  EXPECT_FALSE(r.error[200] < 0.1);  // the check the exploring loop passes
}

TEST(SensorimotorRls, MildlyNonlinearPlantNearTheOperatingPoint) {
  const LoopResult r = learn_in_closed_loop(tangent_plant(), 0.5, 200);
  EXPECT_LT(r.error[200], 0.1);
  RecordProperty("error_200", std::to_string(r.error[200]));
}

TEST(SensorimotorRls, ForgettingFollowsAChangedPlant) {
  // The camera's scale changes by 30 % after 300 steps; exploration never ends (floor). With lambda_f < 1 the estimate
  // follows, with lambda_f = 1 the first 300 samples hold it back.
  const auto run = [](double lambda_f) {
    Eigen::Matrix2d J;
    J << 320.0, 60.0, -45.0, 280.0;
    InverseJacobianRls rls(2, 2, {.lambda_f = lambda_f});
    ExplorationNoise noise(2, {.sigma0 = 0.5, .half_life = 50, .floor = 0.2, .seed = 3});
    Eigen::Vector2d q(0.3, 0.1);
    for (int k = 0; k < 500; ++k) {
      if (k == 300) J *= 1.3;
      const Eigen::Vector2d dq = kStep * (-5.0 * rls.C() * (J * q) + noise.next());
      rls.update(J * dq, dq);
      q += dq;
    }
    return rls.relative_error(J.inverse());
  };
  const double forgetting = run(0.95), remembering = run(1.0);
  EXPECT_LT(forgetting, 0.01);
  EXPECT_GT(remembering, 0.1);
  RecordProperty("forgetting", std::to_string(forgetting));
  RecordProperty("remembering", std::to_string(remembering));
}

TEST(SensorimotorRls, TinyExcitationIsSkipped) {
  InverseJacobianRls rls(2, 2, {.min_excitation = 1e-3});
  EXPECT_FALSE(rls.update(Eigen::Vector2d(1e-4, 0.0), Eigen::Vector2d(1.0, 0.0)));
  EXPECT_EQ(rls.samples(), 0);
  EXPECT_TRUE(rls.C().isZero(0.0));
  EXPECT_TRUE(rls.update(Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.5, 0.0)));
  EXPECT_EQ(rls.samples(), 1);
  EXPECT_NEAR(rls.C()(0, 0), 0.5, 1e-5);
}

TEST(SensorimotorRls, JsonRoundTripContinuesLearning) {
  InverseJacobianRls a(2, 3, {.lambda_f = 0.99});
  Rng rng(5, "rls-json");
  Eigen::MatrixXd truth(2, 3);
  truth << 0.01, -0.002, 0.003, 0.001, 0.02, -0.004;
  const auto pair = [&] {
    Eigen::Vector3d ds(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-5, 5));
    return std::pair<Eigen::VectorXd, Eigen::VectorXd>{ds, truth * ds};
  };
  for (int k = 0; k < 5; ++k) {
    const auto [ds, dq] = pair();
    a.update(ds, dq);
  }
  InverseJacobianRls b = InverseJacobianRls::from_json(nlohmann::json::parse(a.to_json().dump()));
  EXPECT_EQ(b.samples(), a.samples());
  EXPECT_EQ(b.C(), a.C());
  for (int k = 0; k < 5; ++k) {
    const auto [ds, dq] = pair();
    a.update(ds, dq);
    b.update(ds, dq);
  }
  EXPECT_EQ(b.C(), a.C());
  EXPECT_EQ(b.P(), a.P());
}

// ---------------------------------------------------------------------------------------------------------------------
// Exploration noise

TEST(SensorimotorExploration, UniformWithTheStatedStdAndHalfLife) {
  ExplorationNoise noise(3, {.sigma0 = 0.4, .half_life = 1e9, .floor = 0.0, .seed = 2});
  const double bound = std::sqrt(3.0) * 0.4;
  double sum2 = 0.0, peak = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd eta = noise.next();
    sum2 += eta.squaredNorm();
    peak = std::max(peak, eta.cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(std::sqrt(sum2 / (3.0 * n)), 0.4, 0.01);
  EXPECT_LE(peak, bound);
  EXPECT_GT(peak, 0.99 * bound);  // uniform: the edges are reached

  ExplorationNoise decaying(2, {.sigma0 = 0.4, .half_life = 25, .floor = 0.05, .seed = 2});
  EXPECT_DOUBLE_EQ(decaying.sigma(), 0.4);
  for (int k = 0; k < 25; ++k) decaying.next();
  EXPECT_DOUBLE_EQ(decaying.sigma(), 0.2);
  for (int k = 0; k < 1000; ++k) decaying.next();
  EXPECT_DOUBLE_EQ(decaying.sigma(), 0.05);  // held at the floor
}

TEST(SensorimotorExploration, SeededStreamsRepeat) {
  ExplorationNoise a(2, {.seed = 9}), b(2, {.seed = 9}), c(2, {.seed = 10});
  const Eigen::VectorXd va = a.next(), vb = b.next(), vc = c.next();
  EXPECT_EQ(va, vb);
  EXPECT_NE(va, vc);
}

// ---------------------------------------------------------------------------------------------------------------------
// Neural gas

// The saccade map of a pinhole eye with pan then tilt: the pan and tilt that foveate pixel (x, y), f in pixels.
Eigen::VectorXd foveating_motion(const Eigen::VectorXd& s) {
  const double f = 200.0;
  return Eigen::Vector2d(std::atan2(s.x(), f), std::atan2(s.y(), std::hypot(s.x(), f)));
}

Eigen::VectorXd random_retinal_error(Rng& rng) {
  return Eigen::Vector2d(rng.uniform(-240, 240), rng.uniform(-180, 180));
}

NeuralGas trained_gas(NeuralGasOptions options, int samples) {
  NeuralGas gas(2, 2, options);
  Rng rng(21, "gas-train");
  for (int k = 0; k < samples; ++k) {
    const Eigen::VectorXd s = random_retinal_error(rng);
    gas.train(s, foveating_motion(s));
  }
  return gas;
}

// Median |prediction - truth| on fresh points, as a fraction of the output's range (the wider axis).
double median_error_fraction(const NeuralGas& gas) {
  Rng rng(22, "gas-test");
  std::vector<double> errors;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::VectorXd s = random_retinal_error(rng);
    const Eigen::VectorXd y = foveating_motion(s);
    lo = lo.cwiseMin(y);
    hi = hi.cwiseMax(y);
    errors.push_back((gas.predict(s) - y).norm());
  }
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  return errors[errors.size() / 2] / (hi - lo).maxCoeff();
}

constexpr double kGasTolerance = 0.01;  // of the output range

TEST(SensorimotorNeuralGas, LearnsTheSaccadeMap) {
  const NeuralGas gas = trained_gas({}, 2000);
  EXPECT_EQ(gas.samples(), 2000);
  EXPECT_EQ(gas.units().size(), 50u);
  EXPECT_EQ(gas.recent().size(), 300u);
  const double e = median_error_fraction(gas);
  EXPECT_LT(e, kGasTolerance);
  RecordProperty("median_error_fraction", std::to_string(e));
}

TEST(SensorimotorNeuralGas, ConstantUnitsLearnItCoarser) {
  NeuralGasOptions o;
  o.local_linear = false;
  const double e = median_error_fraction(trained_gas(o, 2000));
  EXPECT_LT(e, 0.08);
  RecordProperty("median_error_fraction", std::to_string(e));
}

TEST(SensorimotorNeuralGas, UntrainedOrSingleUnitGasFails) {
  const double untrained = median_error_fraction(trained_gas({}, 0));
  NeuralGasOptions one;
  one.units = 1;
  const double single = median_error_fraction(trained_gas(one, 2000));
  EXPECT_FALSE(untrained < kGasTolerance);
  EXPECT_FALSE(single < kGasTolerance);  // one affine map for the whole field
  RecordProperty("untrained", std::to_string(untrained));
  RecordProperty("single_unit", std::to_string(single));
}

TEST(SensorimotorNeuralGas, JsonRoundTripPredictsExactly) {
  for (const auto mode : {NeuralGasOptions::Prediction::winner, NeuralGasOptions::Prediction::soft}) {
    NeuralGasOptions o;
    o.prediction = mode;
    const NeuralGas a = trained_gas(o, 500);
    NeuralGas b = NeuralGas::from_json(nlohmann::json::parse(a.to_json().dump()));
    EXPECT_EQ(b.samples(), a.samples());
    EXPECT_EQ(b.recent().size(), a.recent().size());
    Rng rng(23, "gas-json");
    for (int k = 0; k < 200; ++k) {
      const Eigen::VectorXd s = random_retinal_error(rng);
      EXPECT_EQ(b.predict(s), a.predict(s));
    }
    NeuralGas a2 = a;
    const Eigen::Vector2d s(30.0, -20.0);
    a2.train(s, foveating_motion(s));
    b.train(s, foveating_motion(s));
    EXPECT_EQ(b.predict(s), a2.predict(s));  // the schedule resumes where it stood
  }
}

// ---------------------------------------------------------------------------------------------------------------------
// VOR

constexpr double kGyroPeriod = 0.01;  // s: a 100 Hz IMU
constexpr double kSimStep = 0.001;    // s
constexpr double kAmplitude = 1.0;    // rad/s
constexpr double kFrequency = 1.0;    // Hz

double head_velocity(double t) { return kAmplitude * std::sin(2.0 * std::numbers::pi * kFrequency * t); }

// How the gyro behaves in one run.
struct GyroScript {
  double stall_from = std::numeric_limits<double>::infinity();  // s
  double stall_until = std::numeric_limits<double>::infinity();
  enum class Fault { frozen, silent, nan } fault = Fault::frozen;
};

struct VorRun {
  std::vector<double> t, command, slip;
  double rms(const std::vector<double>& v, double from, double to) const {
    double sum = 0.0;
    int n = 0;
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i] >= from && t[i] < to) sum += v[i] * v[i], ++n;
    return std::sqrt(sum / n);
  }
};

// A sinusoidal head rotation, an ideal eye (velocity = command) and, with a Vor, the gyro sampled at 100 Hz. Slip is
// the gaze's velocity in space: head plus eye.
VorRun run_vor(Vor* vor, double duration, GyroScript script = {}, double slip_period = kStep) {
  VorRun r;
  double next_gyro = 0.0, next_slip = 0.0, frozen = 0.0;
  bool have_frozen = false;
  const int steps = static_cast<int>(std::lround(duration / kSimStep));
  for (int i = 0; i <= steps; ++i) {
    const double t = i * kSimStep;
    if (vor && t + 1e-12 >= next_gyro) {
      const bool faulty = t >= script.stall_from && t < script.stall_until;
      if (!faulty) {
        vor->on_gyro(t, head_velocity(t));
        have_frozen = false;
      } else if (script.fault == GyroScript::Fault::frozen) {
        if (!have_frozen) frozen = head_velocity(t), have_frozen = true;
        vor->on_gyro(t, frozen);
      } else if (script.fault == GyroScript::Fault::nan) {
        vor->on_gyro(t, std::numeric_limits<double>::quiet_NaN());
      }
      next_gyro += kGyroPeriod;
    }
    const double command = vor ? vor->command(t) : 0.0;
    const double slip = head_velocity(t) + command;
    if (vor && t + 1e-12 >= next_slip) {
      vor->on_slip(t, slip);
      next_slip += slip_period;
    }
    r.t.push_back(t);
    r.command.push_back(command);
    r.slip.push_back(slip);
  }
  return r;
}

TEST(SensorimotorVor, CancelsTheHeadRotation) {
  Vor vor;
  const VorRun on = run_vor(&vor, 5.0);
  const VorRun off = run_vor(nullptr, 5.0);
  const double head_rms = kAmplitude / std::sqrt(2.0);
  // After the start's fade-in (several fade_in constants).
  const double ratio_on = on.rms(on.slip, 1.0, 5.0) / head_rms;
  const double ratio_off = off.rms(off.slip, 1.0, 5.0) / head_rms;
  EXPECT_LE(ratio_on, 0.05);
  EXPECT_NEAR(ratio_off, 1.0, 0.01);  // the twin: the slip is the head's rotation
  EXPECT_FALSE(vor.stalled());
  EXPECT_NEAR(vor.weight(), 1.0, 1e-9);
  RecordProperty("slip_ratio", std::to_string(ratio_on));
}

// The command from the stall on: it never grows past its value at the stall and is ~0 a few fade constants on.
void expect_fades(const VorRun& r, double stall, double settled) {
  const auto at = [&](double t) { return static_cast<size_t>(std::lround(t / kSimStep)); };
  const double at_stall = std::abs(r.command[at(stall)]);
  ASSERT_GT(at_stall, 0.9 * kAmplitude);
  // The start's fade-in leaves the weight 1e-10 short of 1 and still closing: hence the relative 1e-9.
  for (size_t i = at(stall); i < r.t.size(); ++i) ASSERT_LE(std::abs(r.command[i]), at_stall * (1 + 1e-9)) << r.t[i];
  EXPECT_LT(std::abs(r.command[at(settled)]), 0.01 * at_stall);
}

TEST(SensorimotorVor, FrozenGyroFadesOut) {
  const double stall = 2.25;  // ω's peak
  Vor vor;
  const VorRun r = run_vor(&vor, 3.5, {.stall_from = stall, .fault = GyroScript::Fault::frozen});
  // Detection takes freeze_samples samples, then five fade constants.
  expect_fades(r, stall, stall + vor.options().freeze_samples * kGyroPeriod + 5 * vor.options().fade);
  EXPECT_TRUE(vor.stalled());
  EXPECT_LT(vor.weight(), 0.01);
}

TEST(SensorimotorVor, SilentGyroFadesOut) {
  const double stall = 2.25;
  for (const auto fault : {GyroScript::Fault::silent, GyroScript::Fault::nan}) {
    Vor vor;
    const VorRun r = run_vor(&vor, 3.5, {.stall_from = stall, .fault = fault});
    expect_fades(r, stall, stall + vor.options().timeout + 5 * vor.options().fade);
    EXPECT_TRUE(vor.stalled());
  }
}

TEST(SensorimotorVor, WithoutStallDetectionTheFrozenValueIsHeld) {
  const double stall = 2.25;
  for (const auto fault : {GyroScript::Fault::frozen, GyroScript::Fault::silent}) {
    Vor vor({.timeout = std::numeric_limits<double>::infinity(), .freeze_samples = 0});
    const VorRun r = run_vor(&vor, 3.5, {.stall_from = stall, .fault = fault});
    const double held = r.command[static_cast<size_t>(std::lround(stall / kSimStep))];
    // The last good sample: the stall's own (frozen) or the one before it (silent).
    const double last = fault == GyroScript::Fault::frozen ? stall : stall - kGyroPeriod;
    EXPECT_NEAR(held, -head_velocity(last), 1e-9);
    EXPECT_NEAR(r.command.back(), held, 1e-9);  // over a second on, the eye still runs at the head's old speed
    EXPECT_FALSE(vor.stalled());
  }
}

TEST(SensorimotorVor, FadesBackInWhenTheGyroReturns) {
  Vor vor;
  const VorRun r = run_vor(&vor, 5.0, {.stall_from = 2.25, .stall_until = 3.0});
  EXPECT_LE(r.rms(r.slip, 3.5, 5.0) / (kAmplitude / std::sqrt(2.0)), 0.05);
  EXPECT_FALSE(vor.stalled());
  EXPECT_NEAR(vor.weight(), 1.0, 1e-6);
}

TEST(SensorimotorVor, LearnsItsGainFromRetinalSlip) {
  Vor learning({.gain = 0.5, .learn_gain = true});
  run_vor(&learning, 10.0);
  EXPECT_GT(learning.gain(), 0.9);
  EXPECT_LT(learning.gain(), 1.1);
  RecordProperty("gain", std::to_string(learning.gain()));

  Vor fixed({.gain = 0.5, .learn_gain = false});
  run_vor(&fixed, 10.0);
  EXPECT_DOUBLE_EQ(fixed.gain(), 0.5);
}

// ---------------------------------------------------------------------------------------------------------------------
// PD on a difference

TEST(SensorimotorPd, ProportionalPlusFiniteDifference) {
  PdOnDifference pd(2.0, 0.5);
  const double dt = 0.04;
  // e = a - b grows 0.3 per second.
  EXPECT_DOUBLE_EQ(pd.update(0.10, 0.05, dt), 2.0 * 0.05);  // first update: no derivative yet
  EXPECT_NEAR(pd.update(0.10 + 0.3 * dt, 0.05, dt), 2.0 * (0.05 + 0.3 * dt) + 0.5 * 0.3, 1e-12);
  PdOnDifference p_only(2.0, 0.0);
  p_only.update(0.10, 0.05, dt);
  EXPECT_NEAR(p_only.update(0.10 + 0.3 * dt, 0.05, dt), 2.0 * (0.05 + 0.3 * dt), 1e-12);  // the twin: no kd term
  pd.reset();
  EXPECT_DOUBLE_EQ(pd.update(0.2, 0.0, dt), 2.0 * 0.2);
}

TEST(SensorimotorPd, NeckHeadsForTheTarget) {
  // Eq. 11 with one eye angle in the head: the eye holds the target (eye = target - neck), the PD drives the neck
  // until the eye is centred. Without gains the neck stays put.
  const auto run = [](double kp, double kd) {
    PdOnDifference pd(kp, kd);
    const double target = 0.4;
    double neck = 0.0;
    for (int k = 0; k < 100; ++k) neck += kStep * pd.update(target - neck, 0.0, kStep);
    return neck;
  };
  EXPECT_NEAR(run(3.0, 0.05), 0.4, 1e-3);
  EXPECT_DOUBLE_EQ(run(0.0, 0.0), 0.0);
}

// learned.json carries each VOR's gain: a later controller whose VOR learns its gain goes on from the saved one (0.7,
// where its own options say 0.2); the twin, a VOR with a set gain, keeps the 0.2 it is set to.
double reloaded_vor_gain(bool learn) {
  SensorimotorOptions o;
  o.vor = true;
  o.vor_options.gain = 0.7;
  o.vor_options.learn_gain = true;
  const SensorimotorController::Joints joints{
      .pan = "pan", .tilt = "tilt", .second_pan = "", .neck_pan = "", .neck_tilt = ""};
  const std::map<JointName, Eigen::Vector3d> axes{{"pan", Eigen::Vector3d::UnitZ()},
                                                  {"tilt", Eigen::Vector3d::UnitY()}};
  const SensorimotorController first(o, joints, {0, 0}, axes, {});
  const auto file = test::scratch_dir("vor_gains") / "learned.json";
  std::ofstream(file) << first.learned_state();
  o.vor_options.gain = 0.2;
  o.vor_options.learn_gain = learn;
  o.load = file.string();
  const SensorimotorController later(o, joints, {0, 0}, axes, {});
  std::filesystem::remove_all(file.parent_path());
  return later.diagnostics().back();  // vor_gain, the pan VOR's
}

TEST(SensorimotorVor, ALearningVorGoesOnFromTheGainItSaved) { EXPECT_DOUBLE_EQ(reloaded_vor_gain(true), 0.7); }

TEST(SensorimotorVor, ASetGainIsKeptWhateverWasSaved) { EXPECT_DOUBLE_EQ(reloaded_vor_gain(false), 0.2); }

// A one-eye controller (joints pan and tilt) that starts from this map and C and learns nothing more; its map fires
// from the first pair.
std::unique_ptr<SensorimotorController> learned_eye(const NeuralGas& gas, const InverseJacobianRls& rls,
                                                    SensorimotorOptions o) {
  nlohmann::json j{{"controller", "sensorimotor"},
                   {"eyes", {{{"pan", "pan"}, {"tilt", "tilt"}, {"jacobian", rls.to_json()}, {"map", gas.to_json()}}}}};
  const auto file = test::scratch_dir("learned_eye") / "learned.json";
  std::ofstream(file) << j.dump();
  o.learn_jacobian = o.learn_saccades = false;
  o.map_min_samples = 1;
  o.second_eye = false;
  o.load = file.string();
  const SensorimotorController::Joints joints{
      .pan = "pan", .tilt = "tilt", .second_pan = "", .neck_pan = "", .neck_tilt = ""};
  auto c = std::make_unique<SensorimotorController>(
      o, joints, std::array<size_t, 2>{0, 0}, std::map<JointName, Eigen::Vector3d>{}, std::map<JointName, double>{});
  std::filesystem::remove_all(file.parent_path());
  return c;
}

// A frame's decision reaches the joints one latency after the frame, and the gyro's renewals between frames act on
// the decision that has arrived: a saccade decided at a frame does not start before its latency has passed. The
// twin, the same controller without a latency, starts the saccade at the next gyro sample.
std::vector<double> pan_rates_after_a_jump(double latency) {
  // A learned.json whose map and C say: turn the pan by -0.004 rad a pixel of error (a target to the right, pan to
  // the right being negative).
  NeuralGas gas(2, 2, NeuralGasOptions{.units = 4});
  InverseJacobianRls rls(2, 2);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d s(std::cos(0.7 * k) * 60.0, std::sin(1.3 * k) * 60.0);
    gas.train(s, -0.004 * s);
    rls.update(s, -0.004 * s);
  }
  SensorimotorOptions o;
  o.ballistic_saccades = true;
  o.latency = latency;
  const auto controller = learned_eye(gas, rls, o);
  SensorimotorController& c = *controller;
  const std::vector<JointState> still{{"pan", 0.0, 0.0}, {"tilt", 0.0, 0.0}};
  Percept p;
  p.t = 0.0;
  p.dt = 0.04;
  p.cameras = {Intrinsics{.width = 256, .height = 256, .fx = 220.0, .fy = 220.0, .cx = 128.0, .cy = 128.0}};
  p.targets = {Target{.valid = true, .pixel = {188.0, 128.0}}};  // 60 px right: above the saccade threshold
  p.joints = still;
  c.update(p);
  std::vector<double> pan;
  for (int tick = 1; tick <= 6; ++tick) {
    const auto out = c.on_gyro(0.005 * tick, Eigen::Vector3d::Zero(), still);
    pan.push_back(out.empty() ? std::nan("") : out.front().value);
  }
  return pan;
}

TEST(SensorimotorLatency, AFramesSaccadeStartsOnceItsLatencyHasPassed) {
  const auto pan = pan_rates_after_a_jump(0.02);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isnan(pan[k])) << "tick " << k + 1;  // nothing has arrived yet
  EXPECT_LT(pan[3], -1.0);                                                          // at 0.02 s: turning right, rad/s
  EXPECT_LT(pan[5], -1.0);
}

TEST(SensorimotorLatency, WithoutALatencyTheSaccadeStartsAtOnce) {
  const auto pan = pan_rates_after_a_jump(0.0);
  EXPECT_LT(pan[0], -1.0);
}

// A saccade executed as per-frame rates (the paper preset's, not ballistic) under a 20 ms latency, on an eye that
// integrates the rate it is given: a frame's rate reaches it one latency after the frame and holds until the next
// frame's arrives. The map and C are exact, so the goal is the target; returns how far the eye went past it (deg).
double saccade_overshoot_deg(bool lead, double step_gain) {
  constexpr double f = 220.0, latency = 0.02, target = 10.0 * std::numbers::pi / 180.0;
  NeuralGas gas(2, 2, NeuralGasOptions{.units = 4, .local_linear = true});
  InverseJacobianRls rls(2, 2);
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d s(std::cos(0.7 * k) * 60.0, std::sin(1.3 * k) * 60.0);
    gas.train(s, -Eigen::Vector2d(std::atan(s.x() / f), std::atan(s.y() / f)));
    rls.update(s, -s / f);
  }
  SensorimotorOptions o;
  o.saccade_lead = lead;
  o.saccade_step_gain = step_gain;
  o.latency = latency;
  const auto c = learned_eye(gas, rls, o);
  // 1 ms steps: frames every 40, each frame's rate applied from 20 ms after it.
  double q = 0.0, rate = 0.0, worst = 0.0, pending = 0.0, due = -1.0;
  for (int ms = 0; ms <= 600; ++ms) {
    const double t = 1e-3 * ms;
    if (due >= 0.0 && t >= due - 1e-9) {
      rate = pending;
      due = -1.0;
    }
    if (ms % 40 == 0) {
      Percept p;
      p.t = t;
      p.dt = 0.04;
      p.cameras = {Intrinsics{.width = 256, .height = 256, .fx = f, .fy = f, .cx = 128.0, .cy = 128.0}};
      p.targets = {Target{.valid = true, .pixel = {128.0 - f * std::tan(target - q), 128.0}}};
      p.joints = {{"pan", q, rate}, {"tilt", 0.0, 0.0}};
      for (const auto& cmd : c->update(p))
        if (cmd.joint == "pan") pending = cmd.value;
      due = t + latency;
    }
    q += 1e-3 * rate;
    worst = std::max(worst, q - target);
  }
  return worst * 180.0 / std::numbers::pi;
}

TEST(SensorimotorSaccade, RatesCountedFromWhereTheEyeWillBeDoNotOvershoot) {
  EXPECT_LT(saccade_overshoot_deg(true, 1.0), 0.2);
}

// The twin: each frame's rate counted from the encoders' reading, a latency before it acts, carries the eye past the
// goal (the paper preset's execution before the lead, 0.8 of the motion left a frame, overshoots as well).
TEST(SensorimotorSaccade, RatesCountedFromTheEncodersOvershootUnderTheLatency) {
  EXPECT_GT(saccade_overshoot_deg(false, 1.0), 2.0);
  EXPECT_GT(saccade_overshoot_deg(false, 0.8), 1.0);
}

}  // namespace
}  // namespace gazelab
