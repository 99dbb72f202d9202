"""Pursuit asserted: uc9_pendulum's expect: bounds the gaze's gain, phase lag and RMS retinal error against the
swinging ball (metrics.json's oscillation figures, from the report's sine fits), each bound derived in the scenario
from the step response's. The same `gazelab test` passes as shipped and fails, on exactly those three, with the
eye loop's gain at a quarter of Table 2's. uc9_pendulum_best's predictive pursuit meets issue 11's bounds (gain
0.9-1.1, phase within 10 deg, RMS retinal error at most 3 deg) and fails all three with it switched off."""

import os
import shutil
import subprocess
import tempfile
import unittest

import suite_table

BINARY = os.environ["GAZELAB_BINARY"]
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PENDULUM = os.path.join(ROOT, "scenarios", "uc9_pendulum.yaml")
PENDULUM_BEST = os.path.join(ROOT, "scenarios", "uc9_pendulum_best.yaml")
# The pursuit expectations, as the table prints them.
PURSUIT = (("oscillation.gain", ">= 0.64"), ("oscillation.phase_deg", ">= -60"), ("oscillation.rms_retinal_error", "< 14"))
PURSUIT_BEST = (
    ("oscillation.gain", "between 0.9 and 1.1"),
    ("oscillation.phase_deg", "between -10 and 10"),
    ("oscillation.rms_retinal_error", "<= 3"),
)


def verdicts(stdout, scenario="uc9_pendulum"):
    return suite_table.verdicts(stdout, scenario)


class Pursuit(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="gazelab-pursuit-")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def run_test(self, *sets, scenario=PENDULUM):
        args = [BINARY, "test", scenario, "--out", os.path.join(self.tmp, "runs")]
        for s in sets:
            args += ["--set", s]
        return subprocess.run(args, capture_output=True, text=True)

    def test_as_shipped_the_gaze_follows_the_swing(self):
        p = self.run_test()
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        v = verdicts(p.stdout)
        for key in PURSUIT:
            self.assertEqual(v.get(key), "pass", p.stdout)

    def test_twin_a_quarter_of_the_eye_gain_fails_the_same_bounds(self):
        # Table 2's horizontal eye gains are kp 0.189, kd 0.1: kp at a quarter.
        p = self.run_test("controller.gains.eye_horizontal=[0.04725, 0.1]")
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        v = verdicts(p.stdout)
        for key in PURSUIT:
            self.assertEqual(v.get(key), "FAIL", p.stdout)
        # The tracker still holds the ball: what fails is the pursuit, not the tracking.
        self.assertEqual(v[("tracking.precision_5px", ">= 0.95")], "pass", p.stdout)

    def test_best_predictive_pursuit_follows_at_unity_gain_without_lag(self):
        p = self.run_test(scenario=PENDULUM_BEST)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        v = verdicts(p.stdout, "uc9_pendulum_best")
        for key in PURSUIT_BEST:
            self.assertEqual(v.get(key), "pass", p.stdout)

    def test_twin_best_without_prediction_fails_the_same_bounds(self):
        # eq. 6's PD on the error in the filter's place, the rest of the best preset kept.
        p = self.run_test("controller.predictive=false", scenario=PENDULUM_BEST)
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        v = verdicts(p.stdout, "uc9_pendulum_best")
        for key in PURSUIT_BEST:
            self.assertEqual(v.get(key), "FAIL", p.stdout)
        self.assertEqual(v[("tracking.mean", "<= 1")], "pass", p.stdout)


if __name__ == "__main__":
    unittest.main()
