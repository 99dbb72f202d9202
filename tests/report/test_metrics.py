"""Known-answer tests of scripts/report/metrics.py."""

import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "report"))
import metrics  # noqa: E402


def second_order(t, zeta, wn):
    wd = wn * math.sqrt(1 - zeta ** 2)
    return 1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta ** 2) * np.sin(wd * t))


def bisect(f, a, b, n=200):
    fa = f(a)
    for _ in range(n):
        m = 0.5 * (a + b)
        if (f(m) > 0) == (fa > 0):
            a, fa = m, f(m)
        else:
            b = m
    return 0.5 * (a + b)


class StepInfo(unittest.TestCase):
    def test_second_order_system_matches_analytic_figures(self):
        for zeta, wn in ((0.3, 2 * math.pi), (0.5, 4.0), (0.7, 10.0)):
            with self.subTest(zeta=zeta, wn=wn):
                dt = 1e-3
                t = np.arange(0, 30 / (zeta * wn), dt)
                y = second_order(t, zeta, wn)
                got = metrics.step_info(t, y, reference=1.0)
                yf = lambda s: float(second_order(np.array([s]), zeta, wn)[0])  # noqa: E731
                wd = wn * math.sqrt(1 - zeta ** 2)
                t_peak = math.pi / wd
                t10 = bisect(lambda s: yf(s) - 0.1, 0.0, t_peak)
                t90 = bisect(lambda s: yf(s) - 0.9, 0.0, t_peak)
                overshoot = 100 * math.exp(-math.pi * zeta / math.sqrt(1 - zeta ** 2))
                # Settling: the last time the response leaves the 2% band, found on a fine grid then refined.
                fine = np.arange(0, t[-1], 1e-5)
                out = np.nonzero(np.abs(second_order(fine, zeta, wn) - 1) > 0.02)[0][-1]
                level = 1 + math.copysign(0.02, yf(fine[out]) - 1)
                t_settle = bisect(lambda s: yf(s) - level, fine[out], fine[out + 1])
                self.assertAlmostEqual(got["rise_time"], t90 - t10, delta=dt)
                self.assertAlmostEqual(got["settling_time"], t_settle, delta=dt)
                self.assertAlmostEqual(got["overshoot_pct"], overshoot, delta=0.005 * overshoot)
                self.assertAlmostEqual(got["peak_time"], t_peak, delta=dt)
                self.assertAlmostEqual(got["steady_state_error"], 0.0, delta=1e-6)

    def test_downward_step_and_offset_start(self):
        t = np.arange(0, 20, 0.01)
        y = 5 - 3 * second_order(t, 0.5, 3.0)  # from 5 down to 2
        got = metrics.step_info(t, y, reference=2.5)
        self.assertAlmostEqual(got["y_final"], 2.0, places=4)
        self.assertAlmostEqual(got["overshoot_pct"], 100 * math.exp(-math.pi * 0.5 / math.sqrt(0.75)), delta=0.1)
        self.assertAlmostEqual(got["steady_state_error"], 0.5, places=4)


class SineFit(unittest.TestCase):
    def test_noisy_sine_gain_and_phase_recovered(self):
        rng = np.random.default_rng(7)
        f0 = 0.5
        t = np.arange(0, 20, 1 / 30)
        r = 10 * np.sin(2 * math.pi * f0 * t + 0.3)
        y = 0.8 * 10 * np.sin(2 * math.pi * f0 * t + 0.3 - math.radians(30)) + rng.normal(0, 0.3, t.size) + 1.5
        got = metrics.oscillation(t, r, y, f0, retinal_error=r - y)
        self.assertAlmostEqual(got["gain"], 0.8, delta=0.008)
        self.assertAlmostEqual(got["phase_deg"], -30.0, delta=1.0)
        self.assertAlmostEqual(got["lag_ms"], 30 / 360 / f0 * 1000, delta=1000 / 360 / f0)
        self.assertEqual(got["cycles"], 9)
        self.assertGreater(got["rms_retinal_error"], 0)

    def test_a_trace_with_no_value_or_no_whole_cycle_has_no_fit(self):
        # A run stopped early (a pulled line, a short duration): nothing to fit, and no error either.
        t = np.arange(0, 1.5, 1 / 30)
        nothing = np.full(t.size, np.nan)
        self.assertEqual(metrics.fit_sine(t, nothing, 0.5), {})
        self.assertEqual(metrics.oscillation(t, nothing, nothing, 0.5), {})
        self.assertEqual(metrics.fit_sine(t, np.sin(math.pi * t), 0.5), {})  # under one cycle of 0.5 Hz
        self.assertEqual(metrics.fit_sine(t, np.sin(math.pi * t), 1.0)["cycles"], 1)  # the twin: one cycle fits


class Saccades(unittest.TestCase):
    def test_synthetic_saccade_found_and_measured_within_one_sample(self):
        dt = 1e-3
        t = np.arange(0, 1.5, dt)
        # Trapezoidal velocity: 20 deg in 70 ms starting at 0.5 s (accelerate 15 ms, cruise, decelerate 15 ms).
        start, duration, amplitude, ramp = 0.5, 0.070, 20.0, 0.015
        vmax = amplitude / (duration - ramp)
        v = np.clip(np.minimum(t - start, start + duration - t) / ramp, 0, 1) * vmax
        p = np.cumsum(v) * dt + 3.0
        found = metrics.saccades(t, p)
        self.assertEqual(len(found), 1)
        s = found[0]
        self.assertAlmostEqual(s["start"], start, delta=dt)
        self.assertAlmostEqual(s["duration"], duration, delta=dt)
        self.assertAlmostEqual(s["amplitude"], amplitude, delta=0.1)
        self.assertAlmostEqual(s["peak_velocity"], vmax, delta=0.02 * vmax)

    def test_two_saccades_and_a_slow_drift(self):
        t = np.arange(0, 3, 0.004)
        p = 0.5 * t  # drift of 0.5 deg/s is no saccade
        p = p + np.where(t > 1.0, 10.0, 0.0) - np.where(t > 2.0, 15.0, 0.0)
        found = metrics.saccades(t, p)
        self.assertEqual([round(s["amplitude"]) for s in found], [10, -15])


    def test_pursuit_is_no_saccade_but_a_jump_at_frame_rate_is(self):
        # The pendulum's pursuit: 25 deg at 0.5 Hz (79 deg/s at its fastest), logged at 30 Hz, in 0.2 deg steps as
        # the servos quantise it. Faster than the velocity threshold, but its onset is gentle: no saccade.
        t = np.arange(0, 10, 1 / 30)
        pursuit = np.round(25 * np.sin(math.pi * t) / 0.2) * 0.2
        self.assertEqual(metrics.saccades(t, pursuit), [])
        # The twin: on velocity alone (no acceleration threshold) the same pursuit is a string of "saccades".
        self.assertGreater(len(metrics.saccades(t, pursuit, acceleration=0.0)), 5)
        # A 10 deg jump, done within one frame at 30 Hz, is found.
        jump = np.where(t > 5.0, 10.0, 0.0)
        self.assertEqual([round(s["amplitude"]) for s in metrics.saccades(t, jump)], [10])


class Tracking(unittest.TestCase):
    def test_precision_counts_lost_frames_as_misses(self):
        nan = math.nan
        got = metrics.tracking([1, 2, nan, 10], [0, 0, nan, 0], [0, 0, 0, 0], [0, 0, 0, nan])
        self.assertEqual(got["frames"], 3)
        self.assertEqual(got["lost"], 1)
        self.assertAlmostEqual(got["mean"], 1.5)
        self.assertAlmostEqual(got["precision_2px"], 2 / 3)


if __name__ == "__main__":
    unittest.main()
