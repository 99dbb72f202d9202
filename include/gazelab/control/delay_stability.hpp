#pragma once
// The P-gain stability interval of a second-order plant with dead time,
//   G(s) = k e^{-Ls} / (a2 s^2 + a1 s + a0),  unity feedback,  u = Kc e,
// twice: for the continuous loop (the Hermite-Biehler theorem for quasi-polynomials, as the PTZ nose-tracking paper
// does it after Silva, Datta & Bhattacharyya) and for the loop a simulation or a camera actually runs, where the P law
// acts once a sample through a zero-order hold and the dead time is a whole number of samples (or a fraction more).
// The second is the one that says whether a given gain settles at a given frame rate; the first is its limit as T -> 0.

#include <vector>

namespace gazelab {

// G(s) = k e^{-Ls} / (a2 s^2 + a1 s + a0): all of k, a2, a1, a0 positive (a stable, type-0 plant), L >= 0 in seconds.
struct DelayPlant {
  double k, a2, a1, a0, L;

  // G(0) = k / a0: there is no integrator, so a P loop leaves a steady error.
  double dc_gain() const;
  // Where a unit step settles under P control: G(0) Kc / (1 + G(0) Kc) (0.406 at Kc = 0.5 for the paper's plant).
  double settle_level(double Kc) const;
};

struct ContinuousInterval {
  double lower;               // the loop is stable for lower < Kc < upper
  double upper;               // +infinity where nothing bounds it (L = 0)
  double crossing_frequency;  // rad/s: where the loop oscillates at Kc = upper (NaN where upper is infinite)
};

struct SampledInterval {
  double lower;  // stable for lower < Kc < upper; an infinite end: no bound up to 1e6 x the small-gain margin
  double upper;
};

// The continuous-time interval by the Hermite-Biehler route: the roots z_j of the imaginary part of
// delta*(jw) = (a2 (jw)^2 + a1 jw + a0) e^{jLw} + k Kc (with z = L w; they do not depend on Kc) and the real part at
// them. Throws std::invalid_argument for a plant outside the class above.
ContinuousInterval continuous_interval(const DelayPlant& plant);

// The delay margin of the continuous P loop at Kc: the longest dead time (s) it stays stable with (plant.L is not
// used). At each frequency where |Kc G(jw)| = 1 (G without its delay) the delay that turns the phase to -180 deg is
// (pi + arg(Kc G(jw)) mod 2 pi) / w; the margin is the least of them. +infinity where |Kc G(jw)| < 1 at every
// frequency; 0 where the loop is unstable without delay (Kc <= -a0 / k). At the continuous interval's upper bound
// for a dead time L it is L (0.490 s at Kc = 1 for the paper's plant).
double delay_margin(const DelayPlant& plant, double Kc);

// The first `count` positive roots z_1 < z_2 < ... of the imaginary part (z_j lies in ((j-1) pi, j pi)); z_0 = 0 is
// left out. Needs L > 0.
std::vector<double> imaginary_part_roots(const DelayPlant& plant, int count);

// The gain at which the real part of delta*(jw) vanishes at z = L w: the bound that root sets on Kc
// (gain_at_root(plant, 0) = -a0 / k, the DC condition). Needs L > 0.
double gain_at_root(const DelayPlant& plant, double z);

// The sampled-data interval: P law every T seconds through a zero-order hold, the plant discretised exactly (ZOH) and
// the measurement delayed by delay_steps whole samples, i.e. a dead time of delay_steps * T (plant.L is not used).
SampledInterval sampled_interval(const DelayPlant& plant, double T, int delay_steps);

// The same with the dead time plant.L, which need not be a whole number of samples: L = N T + tau, 0 <= tau < T,
// through the modified z-transform (the measurement at kT is the plant output at kT - L, between two samples).
SampledInterval sampled_interval_fractional(const DelayPlant& plant, double T);

// The spectral radius of the sampled closed loop (companion matrix of its characteristic polynomial): < 1 is stable.
double sampled_spectral_radius(const DelayPlant& plant, double Kc, double T, int delay_steps);
double sampled_spectral_radius_fractional(const DelayPlant& plant, double Kc, double T);

// The sampled closed loop's response to a unit step in the reference, from rest: the plant output at t = 0, T, 2T, ...
// up to `duration` (floor(duration / T) + 1 values). The loop the intervals above describe, run step by step.
std::vector<double> simulate_step(const DelayPlant& plant, double Kc, double T, int delay_steps, double duration);
std::vector<double> simulate_step_fractional(const DelayPlant& plant, double Kc, double T, double duration);

}  // namespace gazelab
