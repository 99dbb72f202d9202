// The P-gain interval of G(s) = k e^{-Ls} / (a2 s^2 + a1 s + a0) under unity feedback, continuous (Hermite-Biehler
// roots) and sampled-data (ZOH, N-sample delay), checked three ways: an independent Nyquist sweep, the spectral radius
// on each side of a bound, and the closed loop run step by step (and once more with an RK4 plant on a fine grid).
// Each behaviour has a twin that fails if the part it rests on is taken away.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "gazelab/control/delay_stability.hpp"

namespace gazelab {
namespace {

constexpr double kPi = std::numbers::pi;

DelayPlant paper_plant(double L = 0.48) { return {2.38, 0.84, 1.0, 1.74, L}; }

// ---- Nyquist, written from G(jw) alone ---------------------------------------------------------------------------
std::complex<double> G(const DelayPlant& p, double w) {
  const std::complex<double> den(p.a0 - p.a2 * w * w, p.a1 * w);
  return p.k * std::exp(std::complex<double>(0, -p.L * w)) / den;
}

struct NyquistResult {
  double lower, upper;
  double first_crossing_w;     // first w where the phase reaches -pi
  double first_crossing_gain;  // 1 / |G| there
};

// Sweeps w over (0, w_max] on a fine grid with the phase unwrapped, finds every crossing of the real axis (phase a
// multiple of -pi) and refines it by bisection. 1 + Kc G has no zero in the right half-plane (G is stable) while
// -1/Kc stays off the curve's real-axis segment: Kc > 0 up to 1 / (largest |G| on the negative real axis), Kc < 0 down
// to -1 / (largest G on the positive real axis, w = 0 included).
NyquistResult nyquist(const DelayPlant& p, double w_max = 400.0, double dw = 1e-3) {
  auto unwrapped = [&](double w, double near_phase) {  // arg G(w), taken within pi of near_phase
    double ph = std::arg(G(p, w));
    while (ph - near_phase > kPi) ph -= 2 * kPi;
    while (ph - near_phase < -kPi) ph += 2 * kPi;
    return ph;
  };
  double max_negative = 0, max_positive = std::abs(G(p, 0.0));
  NyquistResult r{0, 0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double w0 = 0, ph0 = 0;  // G(0) = k/a0 > 0: phase 0
  for (double w1 = dw; w1 <= w_max; w1 += dw) {
    const double ph1 = unwrapped(w1, ph0);
    const double m0 = std::floor(-ph0 / kPi), m1 = std::floor(-ph1 / kPi);
    if (m1 > m0) {  // phase passed -(m0 + 1) pi between w0 and w1
      const double target = -(m0 + 1) * kPi;
      double lo = w0, hi = w1;
      for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        (unwrapped(mid, ph0) > target ? lo : hi) = mid;
      }
      const double w = 0.5 * (lo + hi);
      const double mag = std::abs(G(p, w));
      if (static_cast<long>(m0 + 1) % 2 == 1) {
        max_negative = std::max(max_negative, mag);
        if (std::isnan(r.first_crossing_w)) {
          r.first_crossing_w = w;
          r.first_crossing_gain = 1.0 / mag;
        }
      } else {
        max_positive = std::max(max_positive, mag);
      }
    }
    w0 = w1;
    ph0 = ph1;
  }
  r.upper = max_negative > 0 ? 1.0 / max_negative : std::numeric_limits<double>::infinity();
  r.lower = -1.0 / max_positive;
  return r;
}

// ---- Reading a simulated step response ---------------------------------------------------------------------------
double max_deviation(const std::vector<double>& y, double level, double T, double from_s, double to_s) {
  double m = 0;
  for (size_t i = static_cast<size_t>(from_s / T); i < y.size() && i * T <= to_s; ++i)
    m = std::max(m, std::abs(y[i] - level));
  return m;
}

bool settles(const std::vector<double>& y, double level, double T, double tol) {
  const double end = (y.size() - 1) * T;
  return max_deviation(y, level, T, end - 100.0, end) < tol;
}

// The deviation from the settle level over the last 100 s is many times what it was over 100-200 s.
bool diverges(const std::vector<double>& y, double level, double T) {
  const double end = (y.size() - 1) * T;
  return max_deviation(y, level, T, end - 100.0, end) > 20.0 * max_deviation(y, level, T, 100.0, 200.0);
}

// ---- Plant and settle level ----------------------------------------------------------------------------------------
TEST(DelayStability, TypeZeroPlantSettlesShortOfTheReference) {
  const DelayPlant p = paper_plant();
  EXPECT_NEAR(p.dc_gain(), 2.38 / 1.74, 1e-12);
  EXPECT_NEAR(p.settle_level(0.5), 1.368 * 0.5 / (1 + 1.368 * 0.5), 1e-4);  // 0.41, the reference sheet's figure
  // Twin: a loop with an integrator would settle at 1; the simulation lands on settle_level, not on 1.
  const std::vector<double> y = simulate_step(p, 0.5, 0.04, 12, 300.0);
  EXPECT_NEAR(y.back(), p.settle_level(0.5), 1e-6);
  EXPECT_GT(std::abs(y.back() - 1.0), 0.5);
}

// ---- Continuous interval -------------------------------------------------------------------------------------------
TEST(DelayStabilityContinuous, PaperPlantInterval) {
  const ContinuousInterval c = continuous_interval(paper_plant());
  EXPECT_NEAR(c.lower, -0.7311, 1e-4);
  EXPECT_NEAR(c.upper, 1.0168, 1e-4);
  EXPECT_NEAR(c.upper, 1.0164, 1e-3);             // the paper's upper bound, to its rounding
  EXPECT_NEAR(c.crossing_frequency, 1.95, 0.01);  // rad/s: a period of about 3.2 s
  EXPECT_NEAR(2 * kPi / c.crossing_frequency, 3.2, 0.05);
}

TEST(DelayStabilityContinuous, TheDelayMarginAtTheUpperBoundIsTheDelay) {
  const DelayPlant p = paper_plant();
  EXPECT_NEAR(delay_margin(p, 1.0), 0.490, 0.001);  // the paper's tau_max at Kc = 1
  // Self-consistent with the interval: at the upper bound for a dead time L, the margin is L.
  for (double L : {0.2, 0.32, 0.48, 0.9}) {
    DelayPlant q = p;
    q.L = L;
    EXPECT_NEAR(delay_margin(p, continuous_interval(q).upper), L, 1e-6) << L;
  }
  // Twin: at Kc = 0.5, |Kc G| peaks at 0.91 (the resonance): no crossover, any dead time; below the DC condition
  // the loop is unstable without one.
  EXPECT_TRUE(std::isinf(delay_margin(p, 0.5)));
  EXPECT_EQ(delay_margin(p, -0.8), 0.0);
}

TEST(DelayStabilityContinuous, RootsAreThoseOfEq10AndEq11GivesTheirGains) {
  const DelayPlant p = paper_plant();
  const std::vector<double> z = imaginary_part_roots(p, 6);
  ASSERT_EQ(z.size(), 6u);
  for (size_t i = 0; i < z.size(); ++i) {
    const double j = static_cast<double>(i + 1);
    EXPECT_GT(z[i], (j - 1) * kPi);
    EXPECT_LT(z[i], j * kPi);
    // Eq. 10: cot z = (a2 z^2 - a0 L^2) / (a1 L z), with no Kc in it.
    EXPECT_NEAR(1.0 / std::tan(z[i]), (p.a2 * z[i] * z[i] - p.a0 * p.L * p.L) / (p.a1 * p.L * z[i]), 1e-9);
    // Eq. 11's gain at a root, a1 z / (k L sin z), is the real part's zero there.
    EXPECT_NEAR(gain_at_root(p, z[i]), p.a1 * z[i] / (p.k * p.L * std::sin(z[i])), 1e-9 * (1 + std::abs(z[i])));
  }
  EXPECT_NEAR(z[0] / p.L, continuous_interval(p).crossing_frequency, 1e-12);
}

TEST(DelayStabilityContinuous, PaperLowerBoundIsTheSecondRootNotTheDcCondition) {
  const DelayPlant p = paper_plant();
  const std::vector<double> z = imaginary_part_roots(p, 4);
  // Eq. 11 with l = 2, 4 only: max(K(z2), K(z4)) = K(z2) = -16.41, the paper's -16.4754 to 0.5%.
  const double paper_lower = std::max(gain_at_root(p, z[1]), gain_at_root(p, z[3]));
  EXPECT_NEAR(paper_lower, -16.4754, 0.1);
  // z0 = 0 gives the DC condition a0 + k Kc > 0, and it is the one that binds.
  EXPECT_NEAR(gain_at_root(p, 0.0), -p.a0 / p.k, 1e-12);
  const ContinuousInterval c = continuous_interval(p);
  EXPECT_DOUBLE_EQ(c.lower, -p.a0 / p.k);
  // Twin: a gain between the two lower bounds, which eq. 11 without z0 calls stable, diverges.
  const double Kc = -0.76;
  ASSERT_GT(Kc, paper_lower);
  ASSERT_LT(Kc, c.lower);
  EXPECT_TRUE(diverges(simulate_step(p, Kc, 0.001, 480, 400.0), p.settle_level(Kc), 0.001));
}

TEST(DelayStabilityContinuous, SecondDelay) {
  const ContinuousInterval c = continuous_interval(paper_plant(0.30));
  EXPECT_NEAR(c.upper, 1.5203, 1e-4);
  EXPECT_NEAR(c.lower, -0.7311, 1e-4);
  // Twin: less dead time, more gain: the delay sets the bound.
  EXPECT_GT(c.upper - continuous_interval(paper_plant(0.48)).upper, 0.4);
}

TEST(DelayStabilityContinuous, WithoutTheDelayThereIsNoUpperBound) {
  // Twin of every finite upper bound here: the same plant with L = 0 is stable for every Kc > -a0/k.
  const ContinuousInterval c = continuous_interval(paper_plant(0.0));
  EXPECT_TRUE(std::isinf(c.upper));
  EXPECT_NEAR(c.lower, -0.7311, 1e-4);
  EXPECT_TRUE(std::isinf(nyquist(paper_plant(0.0)).upper));  // the phase never reaches -pi
  // Sampled with no delay samples, the hold alone gives a bound, but one that grows without limit as T shrinks.
  const SampledInterval s40 = sampled_interval(paper_plant(), 0.04, 0);
  const SampledInterval s10 = sampled_interval(paper_plant(), 0.01, 0);
  EXPECT_GT(s40.upper, 20.0);
  EXPECT_GT(s10.upper, 3.5 * s40.upper);
}

TEST(DelayStabilityContinuous, AgreesWithNyquistSweep) {
  for (const DelayPlant& p : {paper_plant(0.48), paper_plant(0.30)}) {
    const ContinuousInterval c = continuous_interval(p);
    const NyquistResult n = nyquist(p);
    EXPECT_NEAR(c.upper, n.upper, 1e-7) << "L = " << p.L;
    EXPECT_NEAR(c.lower, n.lower, 1e-9) << "L = " << p.L;
    // For this plant the first phase crossing of -pi is the binding one: 1/|G| there is the bound.
    EXPECT_NEAR(c.upper, n.first_crossing_gain, 1e-7);
    EXPECT_NEAR(c.crossing_frequency, n.first_crossing_w, 1e-7);
  }
}

TEST(DelayStabilityContinuous, OtherPlantAgreesWithNyquistSweep) {
  // Heavily damped (no resonance peak), slower and with a longer delay.
  const DelayPlant p{0.5, 2.0, 3.0, 1.0, 0.9};
  const ContinuousInterval c = continuous_interval(p);
  const NyquistResult n = nyquist(p);
  EXPECT_NEAR(c.upper, n.upper, 1e-7);
  EXPECT_NEAR(c.lower, n.lower, 1e-9);
  EXPECT_NEAR(c.crossing_frequency, n.first_crossing_w, 1e-7);
  EXPECT_NEAR(c.lower, -2.0, 1e-12);  // -a0/k
  // Twin: the paper's plant's interval would be far off for this one.
  EXPECT_GT(std::abs(c.upper - continuous_interval(paper_plant()).upper), 1.0);
}

TEST(DelayStabilityContinuous, ResonantPlantIsBoundByLaterRoots) {
  // Lightly damped, resonance (10 rad/s) far above pi / L: the upper bound comes from z3 and the lower from z4, not
  // from z1 and the DC condition, and the Nyquist sweep agrees (its binding crossings are not the first ones).
  const DelayPlant p{1.0, 1.0, 0.1, 100.0, 1.0};
  const ContinuousInterval c = continuous_interval(p);
  const NyquistResult n = nyquist(p);
  EXPECT_NEAR(c.upper, n.upper, 1e-6);
  EXPECT_NEAR(c.lower, n.lower, 1e-6);
  const std::vector<double> z = imaginary_part_roots(p, 4);
  EXPECT_NEAR(c.upper, gain_at_root(p, z[2]), 1e-12);
  EXPECT_NEAR(c.lower, gain_at_root(p, z[3]), 1e-12);
  // Twin: z1 and z0 alone (and the first Nyquist crossing alone) give a far wider, wrong interval.
  EXPECT_GT(gain_at_root(p, z[0]), 5 * c.upper);
  EXPECT_GT(n.first_crossing_gain, 5 * c.upper);
  EXPECT_LT(-p.a0 / p.k, 10 * c.lower);
  // Sampled at shrinking T, the loop's bounds close in on these (the error roughly halves with T).
  double last_error = std::numeric_limits<double>::infinity();
  for (const double T : {0.02, 0.01, 0.005}) {
    const SampledInterval s = sampled_interval(p, T, static_cast<int>(std::lround(p.L / T)));
    const double error = std::max(std::abs(s.upper - c.upper), std::abs(s.lower - c.lower));
    EXPECT_LT(error, 0.7 * last_error) << "T = " << T;
    last_error = error;
  }
  EXPECT_LT(last_error, 0.05 * c.upper);
}

// ---- Sampled-data interval -----------------------------------------------------------------------------------------
TEST(DelayStabilitySampled, PaperPlantAt25Hz) {
  const DelayPlant p = paper_plant();
  const SampledInterval s = sampled_interval(p, 0.04, 12);
  EXPECT_NEAR(s.upper, 0.9845, 5e-4);
  EXPECT_NEAR(s.lower, -p.a0 / p.k, 1e-8);  // ZOH keeps the DC gain: the same DC condition
  // Twin: the hold and the frame-rate sampling cost 3.2% of the continuous bound.
  EXPECT_GT(continuous_interval(p).upper - s.upper, 1e-3);
  EXPECT_GT(continuous_interval(p).upper - s.upper, 0.03);
}

TEST(DelayStabilitySampled, SpectralRadiusCrossesOneAtTheBounds) {
  const DelayPlant p = paper_plant();
  const SampledInterval s = sampled_interval(p, 0.04, 12);
  EXPECT_LT(sampled_spectral_radius(p, s.upper - 1e-4, 0.04, 12), 1.0);
  EXPECT_GT(sampled_spectral_radius(p, s.upper + 1e-4, 0.04, 12), 1.0);
  EXPECT_LT(sampled_spectral_radius(p, s.lower + 1e-4, 0.04, 12), 1.0);
  EXPECT_GT(sampled_spectral_radius(p, s.lower - 1e-4, 0.04, 12), 1.0);
  // Twin: the continuous bound, which the 25 Hz loop cannot reach, is outside.
  EXPECT_GT(sampled_spectral_radius(p, continuous_interval(p).upper, 0.04, 12), 1.0);
}

TEST(DelayStabilitySampled, SimulationConfirmsTheBoundsAt25Hz) {
  const DelayPlant p = paper_plant();
  const double T = 0.04;
  // Near a bound the loop's envelope changes by about 0.6% a second (decay at 0.97, growth at 1.0): long runs.
  const std::vector<double> inside = simulate_step(p, 0.97, T, 12, 1500.0);
  EXPECT_TRUE(settles(inside, p.settle_level(0.97), T, 1e-3));
  EXPECT_NEAR(inside.back(), p.settle_level(0.97), 1e-3);
  const std::vector<double> outside = simulate_step(p, 1.0, T, 12, 1500.0);
  EXPECT_TRUE(diverges(outside, p.settle_level(1.0), T));
  EXPECT_FALSE(settles(outside, p.settle_level(1.0), T, 1e-3));

  const std::vector<double> negative_inside = simulate_step(p, -0.70, T, 12, 600.0);
  EXPECT_TRUE(settles(negative_inside, p.settle_level(-0.70), T, 1e-3));
  EXPECT_NEAR(negative_inside.back(), p.settle_level(-0.70), 1e-3);  // -22.6: a P loop with positive feedback
  const std::vector<double> negative_outside = simulate_step(p, -0.76, T, 12, 600.0);
  EXPECT_TRUE(diverges(negative_outside, p.settle_level(-0.76), T));
}

TEST(DelayStabilitySampled, SimulationGrowsAtTheSpectralRadius) {
  // The polynomial is the loop the simulation runs: the envelope's growth per sample over 1000 s matches rho.
  const DelayPlant p = paper_plant();
  const double T = 0.04;
  const std::vector<double> y = simulate_step(p, 1.0, T, 12, 1500.0);
  const double level = p.settle_level(1.0);
  const double early = max_deviation(y, level, T, 400.0, 420.0), late = max_deviation(y, level, T, 1400.0, 1420.0);
  const double rate = std::log(late / early) / (1000.0 / T);
  EXPECT_NEAR(rate, std::log(sampled_spectral_radius(p, 1.0, T, 12)), 2e-6);
  EXPECT_GT(rate, 0);  // twin: it does grow
}

// 1 kHz with 480 steps of delay: a 482-root polynomial, so its interval is computed once for the tests below.
class DelayStabilitySampled1kHz : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { s_ = sampled_interval(paper_plant(), 0.001, 480); }
  static SampledInterval s_;
};
SampledInterval DelayStabilitySampled1kHz::s_{};

TEST_F(DelayStabilitySampled1kHz, CloseToTheContinuousBound) {
  const DelayPlant p = paper_plant();
  EXPECT_NEAR(s_.upper, 1.0160, 5e-4);
  EXPECT_NEAR(s_.lower, -p.a0 / p.k, 1e-8);
  // Twin: 40 times finer sampling takes 96% of the 25 Hz gap to the continuous bound away.
  const double continuous = continuous_interval(p).upper;
  EXPECT_LT(continuous - s_.upper, 2e-3);
  EXPECT_LT(continuous - s_.upper, 0.1 * (continuous - sampled_interval(p, 0.04, 12).upper));
}

TEST_F(DelayStabilitySampled1kHz, GainThatDivergesAt25HzSettlesAt1kHz) {
  // Kc = 1.0 lies between the 25 Hz bound and the 1 kHz one: what fails at the frame rate is the sampling.
  const DelayPlant p = paper_plant();
  ASSERT_LT(1.0, s_.upper);
  const std::vector<double> y = simulate_step(p, 1.0, 0.001, 480, 1500.0);
  EXPECT_TRUE(settles(y, p.settle_level(1.0), 0.001, 1e-3));
  EXPECT_NEAR(y.back(), p.settle_level(1.0), 1e-3);
  EXPECT_TRUE(diverges(simulate_step(p, 1.0, 0.04, 12, 1500.0), p.settle_level(1.0), 0.04));
}

TEST(DelayStabilitySampled, SecondDelayAt1kHzAnd25Hz) {
  const DelayPlant p = paper_plant(0.30);
  const double continuous = continuous_interval(p).upper;
  const SampledInterval fine = sampled_interval(p, 0.001, 300);
  EXPECT_NEAR(fine.upper, continuous, 3e-3);
  EXPECT_LT(fine.upper, continuous);
  // 0.30 s at 25 Hz is 7.5 frames: the fractional route (modified z-transform) lies between 7 and 8 whole frames.
  const SampledInterval frac = sampled_interval_fractional(p, 0.04);
  const SampledInterval seven = sampled_interval(p, 0.04, 7), eight = sampled_interval(p, 0.04, 8);
  EXPECT_LT(frac.upper, seven.upper - 1e-3);
  EXPECT_GT(frac.upper, eight.upper + 1e-3);
  EXPECT_LT(frac.upper, continuous - 1e-3);  // twin: the 25 Hz loop again stops short of the continuous bound
  EXPECT_NEAR(frac.lower, -p.a0 / p.k, 1e-8);
  // The simulation with the half-frame delay agrees: 2% inside settles, 2% outside diverges.
  const std::vector<double> in = simulate_step_fractional(p, 0.98 * frac.upper, 0.04, 1500.0);
  EXPECT_TRUE(settles(in, p.settle_level(0.98 * frac.upper), 0.04, 1e-3));
  const std::vector<double> out = simulate_step_fractional(p, 1.02 * frac.upper, 0.04, 1500.0);
  EXPECT_TRUE(diverges(out, p.settle_level(1.02 * frac.upper), 0.04));
}

TEST(DelayStabilitySampled, FractionalRouteMatchesTheWholeSampleOneOnWholeDelays) {
  const DelayPlant p = paper_plant(0.48);
  const SampledInterval whole = sampled_interval(p, 0.04, 12), frac = sampled_interval_fractional(p, 0.04);
  EXPECT_NEAR(frac.upper, whole.upper, 1e-8);
  EXPECT_NEAR(frac.lower, whole.lower, 1e-8);
  const std::vector<double> a = simulate_step(p, 0.9, 0.04, 12, 30.0), b = simulate_step_fractional(p, 0.9, 0.04, 30.0);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12);
}

// The 25 Hz loop run again from scratch: the plant integrated by RK4 at 0.1 ms with the input held between frames, the
// measurement read off the fine grid L seconds back. No ZOH matrix and no modified z-transform in it.
std::vector<double> fine_grid_loop(const DelayPlant& p, double Kc, double T, double duration) {
  const double h = 1e-4;
  const long per_frame = std::lround(T / h), delay = std::lround(p.L / h);
  const long frames = static_cast<long>(std::floor(duration / T + 1e-9));
  std::vector<double> y_fine{0.0};
  double x1 = 0, x2 = 0, u = 0;
  std::vector<double> out;
  auto f = [&](double a, double b, double& da, double& db) {
    da = b;
    db = (p.k * u - p.a1 * b - p.a0 * a) / p.a2;
  };
  for (long i = 0; i <= frames * per_frame; ++i) {
    if (i % per_frame == 0) {
      out.push_back(x1);
      const double m = i - delay >= 0 ? y_fine[i - delay] : 0.0;
      u = Kc * (1.0 - m);
    }
    double k1a, k1b, k2a, k2b, k3a, k3b, k4a, k4b;
    f(x1, x2, k1a, k1b);
    f(x1 + 0.5 * h * k1a, x2 + 0.5 * h * k1b, k2a, k2b);
    f(x1 + 0.5 * h * k2a, x2 + 0.5 * h * k2b, k3a, k3b);
    f(x1 + h * k3a, x2 + h * k3b, k4a, k4b);
    x1 += h / 6 * (k1a + 2 * k2a + 2 * k3a + k4a);
    x2 += h / 6 * (k1b + 2 * k2b + 2 * k3b + k4b);
    y_fine.push_back(x1);
  }
  return out;
}

TEST(DelayStabilitySampled, StepResponseMatchesAFineGridSimulation) {
  // 12 frames at a gain inside their bound, and 7.5 frames.
  for (const auto& [L, Kc] : {std::pair{0.48, 0.9}, std::pair{0.30, 1.2}}) {
    const DelayPlant p = paper_plant(L);
    const std::vector<double> ours = simulate_step_fractional(p, Kc, 0.04, 30.0);
    const std::vector<double> fine = fine_grid_loop(p, Kc, 0.04, 30.0);
    ASSERT_EQ(ours.size(), fine.size());
    double worst = 0;
    for (size_t i = 0; i < ours.size(); ++i) worst = std::max(worst, std::abs(ours[i] - fine[i]));
    EXPECT_LT(worst, 1e-9) << "L = " << L;
  }
  // Twin: rounding 7.5 frames to 8 is a different loop, visibly.
  const DelayPlant p = paper_plant(0.30);
  const std::vector<double> rounded = simulate_step(p, 1.2, 0.04, 8, 30.0), fine = fine_grid_loop(p, 1.2, 0.04, 30.0);
  double worst = 0;
  for (size_t i = 0; i < fine.size(); ++i) worst = std::max(worst, std::abs(rounded[i] - fine[i]));
  EXPECT_GT(worst, 1e-2);
}

TEST(DelayStability, RejectsPlantsAndLoopsOutsideTheClass) {
  const DelayPlant p = paper_plant();
  EXPECT_THROW(continuous_interval({2.38, 0.84, 0.0, 1.74, 0.48}), std::invalid_argument);
  EXPECT_THROW(continuous_interval({-2.38, 0.84, 1.0, 1.74, 0.48}), std::invalid_argument);
  EXPECT_THROW(continuous_interval({2.38, 0.84, 1.0, 1.74, -0.1}), std::invalid_argument);
  EXPECT_THROW(imaginary_part_roots(paper_plant(0.0), 2), std::invalid_argument);
  EXPECT_THROW(sampled_interval(p, 0.0, 12), std::invalid_argument);
  EXPECT_THROW(sampled_interval(p, 0.04, -1), std::invalid_argument);
  EXPECT_THROW(sampled_interval_fractional(p, -0.04), std::invalid_argument);
  EXPECT_THROW(simulate_step(p, 0.5, 0.04, 12, -1.0), std::invalid_argument);
  // Twin: the same calls with the plant and loop in the class go through.
  EXPECT_NO_THROW(continuous_interval(p));
  EXPECT_NO_THROW(simulate_step(p, 0.5, 0.04, 12, 1.0));
}

}  // namespace
}  // namespace gazelab
