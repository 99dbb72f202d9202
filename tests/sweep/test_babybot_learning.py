"""The Babybot's learning asserted by learning, from nothing: each shipped scenario's expect: bounds what it learns
(babybot_saccades and babybot_saccades_best: each eye's saccade landing error falls as trials accumulate, the last
100 trials' median below 0.8 of the first 100's, and best's lands within 1 deg and foveates within 3 steps; the
neck's map of babybot_development brings the eyes back to the centre of their orbits sooner than eq. 11's PD). The
shipped suite runs them as shipped; here the same `gazelab test` runs each with the part that learns switched off,
and fails on exactly those bounds."""

import os
import shutil
import subprocess
import tempfile
import unittest

import suite_table

BINARY = os.environ["GAZELAB_BINARY"]
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCENARIOS = os.path.join(ROOT, "scenarios")
TREND = [("saccades_learned.eyes.left.trend.ratio", "< 0.8"), ("saccades_learned.eyes.right.trend.ratio", "< 0.8")]
BEST_LANDING = [
    ("saccades_learned.eyes.left.after.landing_error_deg.median", "<= 1"),
    ("saccades_learned.eyes.right.after.landing_error_deg.median", "<= 1"),
]
NECK = [("neck_learned.map.centring_time_s.median", "< 0.4")]


class BabybotLearning(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="gazelab-babybot-")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def run_test(self, name, *sets):
        out = tempfile.mkdtemp(dir=self.tmp)
        args = [BINARY, "test", os.path.join(SCENARIOS, name + ".yaml"), "--out", os.path.join(out, "runs")]
        for s in sets:
            args += ["--set", s]
        p = subprocess.run(args, capture_output=True, text=True)
        # A twin fails its expectations; so does the neck's phase alone (C is not learned in it, by design).
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        return suite_table.verdicts(p.stdout, name), p.stdout

    def test_twin_paper_maps_that_do_not_learn_do_not_land_closer(self):
        v, out = self.run_test("babybot_saccades", "controller.learn_saccades=false")
        for key in TREND:
            self.assertEqual(v.get(key), "FAIL", out)
        # C is still learned: what fails is the maps' learning.
        self.assertEqual(v[("learning.jacobian_error_at_steps.200", "< 0.1")], "pass", out)

    def test_twin_best_maps_that_do_not_learn_neither_land_closer_nor_foveate(self):
        v, out = self.run_test("babybot_saccades_best", "controller.learn_saccades=false")
        for key in TREND + BEST_LANDING:
            self.assertEqual(v.get(key), "FAIL", out)

    def test_twin_without_the_necks_map_the_pd_alone_centres_the_eyes_later(self):
        # The third phase alone, from the eyes' state the paper preset learned (its neck's map left out): the
        # neck's map learns on the first 20 gaze shifts and fires after; the twin never fires it.
        common = ["controller.load=models/heads/babybot/learned_paper.json", "controller.load_neck_map=false",
                  "controller.neck_after_map_samples=0", "stimulus.first_hold=2", "duration=150"]
        v, out = self.run_test("babybot_development", *common)
        self.assertEqual(v.get(NECK[0]), "pass", out)
        v, out = self.run_test("babybot_development", *common, "controller.neck_map=false")
        self.assertEqual(v.get(NECK[0]), "FAIL", out)


if __name__ == "__main__":
    unittest.main()
