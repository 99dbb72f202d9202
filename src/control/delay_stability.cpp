#include "gazelab/control/delay_stability.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace gazelab {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

void check_plant(const DelayPlant& p) {
  const bool finite =
      std::isfinite(p.k) && std::isfinite(p.a2) && std::isfinite(p.a1) && std::isfinite(p.a0) && std::isfinite(p.L);
  // The root bracketing below (one root of the imaginary part per branch of cot) and the sign pattern at Kc = 0 both
  // rest on a stable plant with positive coefficients and gain; outside that class the interval has another shape.
  if (!finite || p.k <= 0 || p.a2 <= 0 || p.a1 <= 0 || p.a0 <= 0 || p.L < 0)
    throw std::invalid_argument("DelayPlant: k, a2, a1, a0 must be finite and positive and L finite and >= 0");
}

void check_period(double T) {
  if (!std::isfinite(T) || T <= 0) throw std::invalid_argument("sampled loop: the period T must be finite and > 0");
}

// ---- Continuous time: the quasi-polynomial delta*(s) = (a2 s^2 + a1 s + a0) e^{Ls} + k Kc -------------------------
// At s = j w, z = L w:
//   delta_r(z) = k Kc + (a0 - a2 w^2) cos z - a1 w sin z
//   delta_i(z) = (a0 - a2 w^2) sin z + a1 w cos z
// delta_i is free of Kc, so its roots are fixed, and by Hermite-Biehler the loop is stable exactly when delta_r
// alternates in sign on them: (-1)^j delta_r(z_j) > 0, j = 0, 1, 2, ... (at Kc = 0 the stable plant satisfies it).

// L^2 delta_i(z) = (a0 L^2 - a2 z^2) sin z + a1 L z cos z: polynomial in z, no division by L.
double imaginary_part(const DelayPlant& p, double z) {
  return (p.a0 * p.L * p.L - p.a2 * z * z) * std::sin(z) + p.a1 * p.L * z * std::cos(z);
}

// The Kc-free part of delta_r.
double real_part_without_gain(const DelayPlant& p, double z) {
  const double w = z / p.L;
  return (p.a0 - p.a2 * w * w) * std::cos(z) - p.a1 * w * std::sin(z);
}

// Bisection to the last bit between lo and hi, f(lo) and f(hi) of opposite signs.
template <class F>
double bisect_root(F f, double lo, double hi) {
  const bool lo_positive = f(lo) > 0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if ((f(mid) > 0) == lo_positive)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

// The j-th positive root (j >= 1) of delta_i. Away from sin z = 0, delta_i = 0 reads
//   cot z = (a2 z^2 - a0 L^2) / (a1 L z)      (the paper's eq. 10 form)
// whose right side increases strictly for z > 0 and whose left side falls from +inf to -inf on each branch
// ((j-1) pi, j pi), so each branch holds exactly one root. At the branch ends L^2 delta_i = a1 L z cos z has the signs
// (-1)^(j-1) and (-1)^j, which brackets it; on the first branch delta_i / z is used instead, so that z_0 = 0 (where
// delta_i / z -> a0 L^2 + a1 L > 0) is not taken.
double imaginary_root(const DelayPlant& p, int j) {
  const double lo = (j - 1) * kPi, hi = j * kPi;
  if (j == 1) {
    auto f = [&p](double z) { return z > 0 ? imaginary_part(p, z) / z : p.a0 * p.L * p.L + p.a1 * p.L; };
    return bisect_root(f, lo, hi);
  }
  return bisect_root([&p](double z) { return imaginary_part(p, z); }, lo, hi);
}

// ---- Sampled data ------------------------------------------------------------------------------------------------
// Plant state x = (y, y'), a2 y'' + a1 y' + a0 y = k u:  x' = A x + B u, y = C x with C = (1, 0).
// Exact ZOH over h: exp([[A, B], [0, 0]] h) = [[Phi(h), Gamma(h)], [0, 1]].
struct Zoh {
  Eigen::Matrix2d Phi;
  Eigen::Vector2d Gamma;
};

Zoh zoh(const DelayPlant& p, double h) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  M(0, 1) = 1.0;
  M(1, 0) = -p.a0 / p.a2;
  M(1, 1) = -p.a1 / p.a2;
  M(1, 2) = p.k / p.a2;
  const Eigen::Matrix3d E = (M * h).exp();
  return {E.topLeftCorner<2, 2>(), E.topRightCorner<2, 1>()};
}

// The loop as it runs: x_{k+1} = Phi x_k + Gamma u_k, u_k = Kc (r - m_k), and the measurement the controller gets at
// t = kT is the plant output at kT - L. With L = N T + tau, 0 <= tau < T:
//   tau = 0:  m_k = C x_{k-N}                                   (a delay line of N samples)
//   tau > 0:  m_k = C Phi(T - tau) x_{k-N-1} + C Gamma(T - tau) u_{k-N-1}
//             (the output T - tau after sample k-N-1, held input u_{k-N-1}: the modified z-transform, exact)
// Both read m_k = c x_{k-D} + d u_{k-D}, so one loop model serves both.
struct SampledLoop {
  Eigen::Matrix2d Phi;
  Eigen::Vector2d Gamma;
  int D;                 // samples back the measurement reads
  Eigen::RowVector2d c;  // measurement from the stored state ...
  double d;              // ... and the stored input
};

SampledLoop make_loop(const DelayPlant& p, double T, int whole_steps, double tau) {
  check_plant(p);
  check_period(T);
  if (whole_steps < 0) throw std::invalid_argument("sampled loop: delay_steps must be >= 0");
  const Zoh full = zoh(p, T);
  SampledLoop loop{full.Phi, full.Gamma, whole_steps, Eigen::RowVector2d(1.0, 0.0), 0.0};
  if (tau > 0) {
    const Zoh part = zoh(p, T - tau);
    loop.D = whole_steps + 1;
    loop.c = Eigen::RowVector2d(1.0, 0.0) * part.Phi;
    loop.d = part.Gamma(0);
  }
  return loop;
}

// plant.L split into whole samples and the rest; a rest within rounding of 0 or T is a whole sample.
SampledLoop make_fractional_loop(const DelayPlant& p, double T) {
  check_plant(p);
  check_period(T);
  const double steps = p.L / T;
  if (steps > 1e7) throw std::invalid_argument("sampled loop: L / T is too large (over 1e7 samples of delay)");
  double whole = std::floor(steps);
  double tau = p.L - whole * T;
  const double snap = 1e-9 * T;
  if (tau < snap) tau = 0;
  if (T - tau < snap) {
    whole += 1;
    tau = 0;
  }
  return make_loop(p, T, static_cast<int>(whole), tau);
}

// M(z)/U(z) = z^{-D} (c (zI - Phi)^{-1} Gamma + d) = z^{-D} n(z) / a(z), so the closed loop's characteristic
// polynomial is z^D a(z) + Kc n(z), monic of degree D + 2 (d = 0 when D = 0). Returned lowest power first.
std::vector<double> characteristic_polynomial(const SampledLoop& s, double Kc) {
  const Eigen::Matrix2d& P = s.Phi;
  const Eigen::Vector2d& G = s.Gamma;
  const double tr = P.trace(), det = P.determinant();
  // adj(zI - Phi) = [[z - P11, P01], [P10, z - P00]] (0-based), so c adj Gamma = (c . Gamma) z + n0'.
  const double n2 = s.d;
  const double n1 = s.c.dot(G) - s.d * tr;
  const double n0 = s.c(0) * (P(0, 1) * G(1) - P(1, 1) * G(0)) + s.c(1) * (P(1, 0) * G(0) - P(0, 0) * G(1)) + s.d * det;
  std::vector<double> poly(s.D + 3, 0.0);
  poly[s.D + 2] += 1.0;
  poly[s.D + 1] += -tr;
  poly[s.D] += det;
  poly[2] += Kc * n2;
  poly[1] += Kc * n1;
  poly[0] += Kc * n0;
  return poly;
}

// Largest root modulus: eigenvalues of the companion matrix, which is already upper Hessenberg, so the real Schur
// form is computed from it directly (skipping the reduction saves about a fifth at 480 steps of delay).
double spectral_radius(const SampledLoop& s, double Kc) {
  // Each evaluation is a dense eigenproblem of the polynomial's degree: bound it rather than run for hours.
  if (s.D > 4000)
    throw std::invalid_argument("sampled loop: over 4000 samples of delay for the spectral radius; sample more slowly");
  const std::vector<double> poly = characteristic_polynomial(s, Kc);
  const int n = static_cast<int>(poly.size()) - 1;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) H(0, i) = -poly[n - 1 - i];
  for (int i = 1; i < n; ++i) H(i, i - 1) = 1.0;
  Eigen::RealSchur<Eigen::MatrixXd> schur(n);
  schur.computeFromHessenberg(H, Eigen::MatrixXd(), false);
  if (schur.info() != Eigen::Success) throw std::runtime_error("sampled loop: the Schur iteration did not converge");
  const Eigen::MatrixXd& Tm = schur.matrixT();
  double rho = 0;
  for (int i = 0; i < n;) {
    if (i + 1 < n && Tm(i + 1, i) != 0.0) {  // a 2x2 block: its two eigenvalues from trace and determinant
      const double a = Tm(i, i), b = Tm(i, i + 1), c = Tm(i + 1, i), dd = Tm(i + 1, i + 1);
      const double half_tr = 0.5 * (a + dd), block_det = a * dd - b * c;
      const double disc = half_tr * half_tr - block_det;
      if (disc < 0)
        rho = std::max(rho, std::sqrt(block_det));
      else
        rho = std::max(rho, std::abs(half_tr) + std::sqrt(disc));
      i += 2;
    } else {
      rho = std::max(rho, std::abs(Tm(i, i)));
      i += 1;
    }
  }
  return rho;
}

// The end of the stable interval around Kc = 0 on one side (direction +1 or -1): scan outwards until the spectral
// radius reaches 1, then close in on the crossing inside the last step.
//
// Scan step: 1/8 of the plant's small-gain margin 1 / max_w |G(jw)| (below it no delay can destabilise the
// continuous loop, so it is the loop's own gain scale; 0.55 for the paper's plant, which has a resonance peak of
// 1.82 at 1.17 rad/s), and 5% of the gain once that is larger, so that a far bound takes few steps. The roots move
// continuously with Kc, so the spectral radius reaches 1 somewhere inside the first step that ends unstable, and that
// crossing is the bound; only an unstable band narrower than one step, entered and left within it, could be missed.
//
// Closing in: Illinois (regula falsi that halves the kept end's value when one end sticks), every third step a
// plain bisection so that a kink in the spectral radius (the dominant root changing) cannot stall it. At 480 steps
// of delay each spectral radius is a 482 x 482 Schur form, so the number of evaluations is what matters.
double boundary(const SampledLoop& s, double direction, double scale) {
  const double first_step = scale / 8;
  const double cap = 1e6 * scale;
  auto excess = [&](double gain) { return spectral_radius(s, direction * gain) - 1.0; };
  if (excess(0.0) >= 0) throw std::runtime_error("sampled loop: unstable at Kc = 0");
  double a = 0, fa = excess(0.0);
  for (;;) {
    const double next = a + std::max(first_step, 0.05 * a);
    if (next > cap) return direction * kInf;
    const double fnext = excess(next);
    if (fnext < 0) {
      a = next;
      fa = fnext;
      continue;
    }
    double b = next, fb = fnext;
    int kept = 0;  // which end was kept last: -1 a, +1 b
    for (int it = 0; it < 300 && b - a > 1e-10 * (scale + b); ++it) {
      double x = (a * fb - b * fa) / (fb - fa);
      if (it % 3 == 2 || !(x > a && x < b)) x = 0.5 * (a + b);
      const double fx = excess(x);
      if (fx >= 0) {
        b = x;
        fb = fx;
        if (kept == -1) fa *= 0.5;
        kept = -1;
      } else {
        a = x;
        fa = fx;
        if (kept == +1) fb *= 0.5;
        kept = +1;
      }
    }
    return direction * 0.5 * (a + b);
  }
}

// 1 / max_w |G(jw)| = min_w |a0 - a2 w^2 + j a1 w| / k. |den|^2 = (a0 - a2 w^2)^2 + a1^2 w^2 has its least value
// at w^2 = (2 a0 a2 - a1^2) / (2 a2^2) when that is positive (a resonance peak), else at w = 0.
double small_gain_margin(const DelayPlant& p) {
  const double peak_w2 = (2 * p.a0 * p.a2 - p.a1 * p.a1) / (2 * p.a2 * p.a2);
  if (peak_w2 <= 0) return p.a0 / p.k;
  const double re = p.a0 - p.a2 * peak_w2;
  return std::sqrt(re * re + p.a1 * p.a1 * peak_w2) / p.k;
}

SampledInterval interval_of(const SampledLoop& s, const DelayPlant& p) {
  const double scale = small_gain_margin(p);
  return {boundary(s, -1.0, scale), boundary(s, +1.0, scale)};
}

std::vector<double> simulate(const SampledLoop& s, double Kc, double T, double duration) {
  if (!std::isfinite(duration) || duration < 0)
    throw std::invalid_argument("simulate_step: duration must be finite and >= 0");
  if (!std::isfinite(Kc)) throw std::invalid_argument("simulate_step: Kc must be finite");
  const double steps = std::floor(duration / T + 1e-9);
  if (steps > 1e8) throw std::invalid_argument("simulate_step: over 1e8 samples");
  const long n = static_cast<long>(steps);
  // Ring of the last D + 1 states and inputs: the measurement reads the pair D samples back.
  const long ring = s.D + 1;
  std::vector<Eigen::Vector2d> xs(ring, Eigen::Vector2d::Zero());
  std::vector<double> us(ring, 0.0);
  std::vector<double> out;
  out.reserve(n + 1);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();  // at rest
  const double r = 1.0;                         // unit step at t = 0
  for (long k = 0;; ++k) {
    out.push_back(x(0));
    if (k == n) break;
    xs[k % ring] = x;
    // Before the first sample has come through the delay the measurement is the rest value 0.
    const long back = k - s.D;
    const double m = back >= 0 ? s.c.dot(xs[back % ring]) + (s.D > 0 ? s.d * us[back % ring] : 0.0) : 0.0;
    const double u = Kc * (r - m);
    us[k % ring] = u;
    x = s.Phi * x + s.Gamma * u;
  }
  return out;
}

}  // namespace

double DelayPlant::dc_gain() const { return k / a0; }

double DelayPlant::settle_level(double Kc) const {
  const double loop = dc_gain() * Kc;
  return loop / (1.0 + loop);
}

std::vector<double> imaginary_part_roots(const DelayPlant& plant, int count) {
  check_plant(plant);
  if (plant.L <= 0) throw std::invalid_argument("imaginary_part_roots: needs a dead time L > 0");
  if (count < 0) throw std::invalid_argument("imaginary_part_roots: count must be >= 0");
  std::vector<double> roots;
  for (int j = 1; j <= count; ++j) roots.push_back(imaginary_root(plant, j));
  return roots;
}

double gain_at_root(const DelayPlant& plant, double z) {
  check_plant(plant);
  if (plant.L <= 0) throw std::invalid_argument("gain_at_root: needs a dead time L > 0");
  return -real_part_without_gain(plant, z) / plant.k;
}

double delay_margin(const DelayPlant& plant, double Kc) {
  check_plant(plant);
  if (plant.a0 + plant.k * Kc <= 0) return 0.0;
  // |Kc G(jw)|^2 - 1 changes sign at the gain crossovers; |G| falls as 1 / w^2 past the resonance, so a scan up to
  // where |Kc| k / (a2 w^2) < 1/2 sees them all.
  const auto loop = [&](double w) {
    const std::complex<double> d(plant.a0 - plant.a2 * w * w, plant.a1 * w);
    return Kc * plant.k / d;
  };
  const auto excess = [&](double w) { return std::norm(loop(w)) - 1.0; };
  const double top = std::sqrt(2.0 * std::abs(Kc) * plant.k / plant.a2) + 10.0;
  double margin = kInf;
  const int steps = 20000;
  double w0 = 1e-9, f0 = excess(w0);
  for (int i = 1; i <= steps; ++i) {
    const double w1 = top * i / steps, f1 = excess(w1);
    if ((f0 > 0) != (f1 > 0)) {
      const double w = bisect_root(excess, w0, w1);
      double phase = std::arg(loop(w)) + kPi;  // the delay's lag that brings the loop to -1
      phase = std::fmod(phase, 2.0 * kPi);
      if (phase < 0) phase += 2.0 * kPi;
      margin = std::min(margin, phase / w);
    }
    w0 = w1;
    f0 = f1;
  }
  return margin;
}

ContinuousInterval continuous_interval(const DelayPlant& plant) {
  check_plant(plant);
  // Without dead time the loop is a second-order polynomial, stable for any Kc with a0 + k Kc > 0: no upper bound.
  if (plant.L == 0) return {-plant.a0 / plant.k, kInf, std::numeric_limits<double>::quiet_NaN()};

  // j = 0, z_0 = 0: delta_r(0) = a0 + k Kc > 0, the DC condition, Kc > -a0/k (-0.7311 for the paper's plant).
  // The paper prints -16.4754 < Kc (eq. 12); that is wrong. Its eq. 11 takes the lower bound as the max over
  // l = 2, 4 only, which leaves out the root z_0 = 0 where the sign alternation starts, and so drops the DC
  // condition. Its number is the l = 2 term, a1 z_2 / (k L sin z_2) = -16.41 with z_2 = 3.3196 (0.4% off, as its
  // 1.0164 is off 1.0168: rounded coefficients; eq. 10 rounded to 0.47 and 0.57 gives -16.455 and 1.0156). Below
  // -a0/k the loop gain at DC is below -1, a real closed-loop root sits in the right half-plane, and a step diverges
  // (at -0.76, say), however far above -16.4 the gain is.
  double lower = gain_at_root(plant, 0.0);
  double upper = kInf;
  double z_upper = std::numeric_limits<double>::quiet_NaN();
  // Even j bound Kc from below, odd j from above. At a root, delta_r's Kc-free part equals -a1 w / sin z, so the
  // bound is a1 z / (k L sin z), whose size exceeds a1 (j-1) pi / (k L): once that passes both bounds so far, no
  // later root can tighten them (for the paper's plant j = 0 and j = 1 set them and z_2 is never needed).
  const double growth = plant.a1 * kPi / (plant.k * plant.L);
  for (int j = 1;; ++j) {
    if ((j - 1) * growth >= std::max(-lower, upper)) break;
    if (j > 10000000) throw std::runtime_error("continuous_interval: the root bounds did not close");
    const double z = imaginary_root(plant, j);
    const double gain = gain_at_root(plant, z);
    if (j % 2 == 1) {
      if (gain < upper) {
        upper = gain;
        z_upper = z;
      }
    } else {
      lower = std::max(lower, gain);
    }
  }
  return {lower, upper, z_upper / plant.L};
}

SampledInterval sampled_interval(const DelayPlant& plant, double T, int delay_steps) {
  return interval_of(make_loop(plant, T, delay_steps, 0.0), plant);
}

SampledInterval sampled_interval_fractional(const DelayPlant& plant, double T) {
  return interval_of(make_fractional_loop(plant, T), plant);
}

double sampled_spectral_radius(const DelayPlant& plant, double Kc, double T, int delay_steps) {
  return spectral_radius(make_loop(plant, T, delay_steps, 0.0), Kc);
}

double sampled_spectral_radius_fractional(const DelayPlant& plant, double Kc, double T) {
  return spectral_radius(make_fractional_loop(plant, T), Kc);
}

std::vector<double> simulate_step(const DelayPlant& plant, double Kc, double T, int delay_steps, double duration) {
  return simulate(make_loop(plant, T, delay_steps, 0.0), Kc, T, duration);
}

std::vector<double> simulate_step_fractional(const DelayPlant& plant, double Kc, double T, double duration) {
  return simulate(make_fractional_loop(plant, T), Kc, T, duration);
}

}  // namespace gazelab
