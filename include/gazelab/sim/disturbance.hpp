#pragma once
// A joint of the world that no controller drives, moved along a set path: the Babybot's torso turning under its
// head (the disturbance a VOR cancels). Sines add up; steps move between angles along a minimum-jerk profile.

#include <string>
#include <vector>

#include "gazelab/core/joint.hpp"

namespace gazelab {

struct DisturbanceSine {
  double amplitude = 0.0;  // rad
  double frequency = 0.0;  // Hz
  double start = 0.0;      // s
  double stop = 1e9;       // s
};

struct DisturbanceStep {
  double t = 0.0;      // s, when the move starts
  double angle = 0.0;  // rad, where it ends
};

struct DisturbanceSpec {
  JointName joint;  // empty: none
  std::vector<DisturbanceSine> sines;
  std::vector<DisturbanceStep> steps;
  double step_time = 0.3;  // s, each step's minimum-jerk move (a real torso motor cannot jump)
  bool enabled() const { return !joint.empty(); }
  double angle(double t) const;  // rad
  double rate(double t) const;   // rad/s
};

}  // namespace gazelab
