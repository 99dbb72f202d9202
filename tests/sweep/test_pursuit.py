"""Pursuit asserted: uc9_pendulum's expect: bounds the gaze's gain, phase lag and RMS retinal error against the
swinging ball (metrics.json's oscillation figures, from the report's sine fits), each bound derived in the scenario
from the step response's. The same `gazelab test` passes as shipped and fails, on exactly those three, with the
eye loop's gain at a quarter of Table 2's."""

import os
import re
import shutil
import subprocess
import tempfile
import unittest

BINARY = os.environ["GAZELAB_BINARY"]
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PENDULUM = os.path.join(ROOT, "scenarios", "uc9_pendulum.yaml")
# The pursuit expectations, as the table prints them.
PURSUIT = (("oscillation.gain", ">= 0.64"), ("oscillation.phase_deg", ">= -60"), ("oscillation.rms_retinal_error", "< 14"))


def verdicts(stdout):
    """(figure, bound) -> verdict, from `gazelab test`'s table."""
    out = {}
    for line in stdout.splitlines():
        m = re.match(r"uc9_pendulum\s+(\S+)\s+(.+?)\s+(\S+)\s+(pass|FAIL)$", line.strip())
        if m:
            out[(m.group(1), m.group(2))] = m.group(4)
    return out


class Pursuit(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="gazelab-pursuit-")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def run_test(self, *sets):
        args = [BINARY, "test", PENDULUM, "--out", os.path.join(self.tmp, "runs")]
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


if __name__ == "__main__":
    unittest.main()
