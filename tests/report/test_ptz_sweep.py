"""The PTZ gain sweep (scripts/ptz_gain_sweep.py) on the real loop: at two dead times, gains 3% inside each
computed sampled-data bound converge and gains 3% outside do not, so the boundary the sweep finds lies within 3% of
the bounds of the loop it runs. The twin: without the dead time the gains above the bounds converge too (the delay
is what bounds Kc from above). Needs GAZELAB_BINARY (set by ctest).

The growth-rate verdict itself is checked on synthetic signals (no binary): a decaying and a growing oscillation,
a slow drift out and in."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
BINARY = os.environ.get("GAZELAB_BINARY", os.path.join(ROOT, "build", "gazelab"))
SWEEP = os.path.join(ROOT, "scripts", "ptz_gain_sweep.py")
sys.path.insert(0, os.path.join(ROOT, "scripts", "report"))
import ptz  # noqa: E402

# The sampled-data bounds of ptz_step's loop (25 Hz, the law through a hold), as `gazelab check` prints them.
BOUNDS = {0.48: (-0.7311, 0.9845), 0.32: (-0.7311, 1.3607)}


def sweep(out, latencies, gains):
    cmd = [sys.executable, SWEEP, "--out", out, "--refine", "0", "--gazelab", BINARY, "-j", "2", "--kc",
           *(f"{k:.4f}" for k in gains)]
    for L in latencies:
        cmd += ["--latency", str(L)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    with open(os.path.join(out, "sweep.json")) as f:
        return json.load(f)


class GainSweep(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="gazelab-ptz-sweep-")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def test_the_boundary_lies_within_three_percent_of_the_sampled_bounds(self):
        gains = sorted({round(b * f, 4) for lo, hi in BOUNDS.values() for b in (lo, hi) for f in (0.97, 1.03)})
        result = sweep(self.dir, list(BOUNDS), gains)
        for p in result["points"]:
            lo, hi = BOUNDS[p["latency"]]
            self.assertAlmostEqual(p["lower_sampled"], lo, places=3)
            self.assertAlmostEqual(p["upper_sampled"], hi, places=3)
            self.assertEqual(p["converging"], lo < p["kc"] < hi, f"L = {p['latency']}, Kc = {p['kc']}")
        for row in result["boundaries"]:
            self.assertLess(row["lower_off_sampled"], 0.03)
            self.assertLess(row["upper_off_sampled"], 0.03)
            # The continuous-time upper bound is higher than the sampled loop's: the sweep tells them apart.
            self.assertGreater(row["upper_continuous"], row["upper_sampled"] * 1.02)

    def test_without_the_dead_time_the_gains_above_the_bounds_converge(self):
        result = sweep(self.dir, [0.0], [1.03 * BOUNDS[0.48][1], 1.03 * BOUNDS[0.32][1]])
        for p in result["points"]:
            self.assertTrue(p["converging"], f"Kc = {p['kc']}")


class GrowthRate(unittest.TestCase):
    t = np.arange(0, 40, 0.04)

    def test_a_decaying_oscillation_dies_and_a_growing_one_grows(self):
        for rate in (-0.01, 0.01):
            y = np.exp(rate * self.t) * np.sin(2 * np.pi * self.t / 3.2)
            self.assertAlmostEqual(ptz.growth_rate(self.t, [y], 0.0), rate, delta=0.004)

    def test_a_drift_out_grows_and_a_drift_in_dies(self):
        self.assertGreater(ptz.growth_rate(self.t, [np.exp(0.05 * self.t)], 0.0), 0.0)
        self.assertLess(ptz.growth_rate(self.t, [1.0 - np.exp(-0.05 * self.t)], 0.0), 0.0)

    def test_a_record_that_ends_at_its_step_has_no_rate(self):
        # ptz_step --set duration=2 ends where its step comes: nothing after t0 to judge (it once gave a NaN window
        # and a failed report).
        self.assertIsNone(ptz.growth_rate(self.t, [np.sin(self.t)], self.t[-1] - 0.05))
        self.assertIsNotNone(ptz.growth_rate(self.t, [np.sin(self.t)], self.t[-1] - 0.2))


if __name__ == "__main__":
    unittest.main()
