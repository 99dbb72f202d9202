// A head defined by files alone: the 2-DoF pan-tilt camera (models/heads/pantilt/) centres a step target with the
// centring controller, which knows only "the pan and tilt joints of the dominant camera".

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "scenario_trace.hpp"

namespace gazelab {
namespace {

// The largest distance of the truth from the image centre over the last quarter second, in pixels.
double settled_error(const test::ScenarioTrace& tr) {
  const auto& K = tr.scenario.cameras;
  const double cx = 0.5 * (K.width - 1), cy = 0.5 * (K.height - 1);
  double worst = 0.0;
  for (size_t k = tr.at(tr.scenario.duration - 0.25); k < tr.size(); ++k)
    worst = std::max(worst, std::hypot(tr["cam_truth_x"][k] - cx, tr["cam_truth_y"][k] - cy));
  return worst;
}

TEST(PanTilt, TheCameraCentresAStepTarget) {
  const auto tr = test::run_trace("pantilt_step.yaml");
  // The target starts 72 px off centre (60 right, 40 down) ...
  const size_t start = tr.at(tr.scenario.controller_start);
  EXPECT_GT(std::hypot(tr["cam_truth_x"][start] - 159.5, tr["cam_truth_y"][start] - 119.5), 70.0);
  // ... and ends within 3 px of it, the camera turned right (negative pan) and down (negative tilt).
  EXPECT_LE(settled_error(tr), 3.0);
  EXPECT_LT(tr["pan_pos"].back(), -10.0);
  EXPECT_LT(tr["tilt_pos"].back(), -6.0);
}

// The same head on DC velocity drives: the centring controller sends rates through the safety layer.
using test::dc_pantilt;

TEST(PanTilt, VelocityCommandsOnDcDrivesCentreItToo) {
  const auto dir = test::scratch_dir("dc-pantilt");
  const auto tr =
      test::run_trace("pantilt_step.yaml", {"head=" + dc_pantilt(dir).string(), "controller.mode=velocity"});
  EXPECT_LE(settled_error(tr), 3.0);
  std::filesystem::remove_all(dir);
}

TEST(PanTilt, AVelocityControllerOnPositionServosIsRefused) {
  const auto p = test::run_gazelab("check " + (data_dir() / "scenarios/pantilt_step.yaml").string() +
                                   " --set controller.mode=velocity");
  EXPECT_EQ(p.exit_code, 2) << p.output;
  EXPECT_NE(p.output.find("controller.mode: the centring controller sends velocity commands; joint pan of head "
                          "pantilt takes position"),
            std::string::npos)
      << p.output;
}

TEST(PanTilt, WithoutTheControllerTheTargetStaysOffCentre) {
  const auto tr = test::run_trace("pantilt_step.yaml", {"controller=none"});
  EXPECT_GT(settled_error(tr), 70.0);
}

}  // namespace
}  // namespace gazelab
