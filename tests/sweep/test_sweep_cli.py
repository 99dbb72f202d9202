"""`gazelab sweep` on the local executor: the product of the axes as run folders, sweep.csv, the bad-input messages,
and an interrupted sweep that resumes by running only its missing points."""

import csv
import glob
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import yaml

BINARY = os.environ["GAZELAB_BINARY"]
DATA = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "sweep"))
SIX = os.path.join(DATA, "six.yaml")


def gazelab(*args):
    return subprocess.run([BINARY, *args], capture_output=True, text=True)


def rows(out):
    with open(os.path.join(out, "sweep.csv"), newline="") as f:
        return list(csv.DictReader(f))


def finished(out):
    return sorted(os.path.basename(os.path.dirname(m)) for m in glob.glob(os.path.join(out, "points", "*", "metrics.json")))


class LocalSweep(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="gazelab-sweep-")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def test_six_points_as_the_product_of_axis_and_seeds(self):
        out = os.path.join(self.tmp, "six")
        p = gazelab("sweep", SIX, "--out", out, "-j", "2")
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        table = rows(out)
        self.assertEqual([(r["tracker.noise_px"], r["seed"]) for r in table],
                         [("0.5", "1"), ("0.5", "2"), ("1.5", "1"), ("1.5", "2"), ("3.0", "1"), ("3.0", "2")])
        # Each point ran its own values: the Rayleigh mean noise * sqrt(pi / 2) within 25% (45 frames).
        for r in table:
            expected = float(r["tracker.noise_px"]) * 1.2533
            self.assertAlmostEqual(float(r["tracking.mean"]), expected, delta=0.25 * expected, msg=r["point"])
        # Seeds differ: the same noise with another seed gives another mean.
        self.assertNotEqual(table[0]["tracking.mean"], table[1]["tracking.mean"])
        self.assertTrue(os.path.isfile(os.path.join(out, "sweep.html")))
        self.assertTrue(os.path.isfile(os.path.join(out, "sweep_report", "against_tracker.noise_px.png")))
        self.assertNotIn("real_time_factor", table[0], "wall-clock figures stay out of sweep.csv")

    def test_interrupted_sweep_resumes_with_only_the_missing_points(self):
        out = os.path.join(self.tmp, "six")
        proc = subprocess.Popen([BINARY, "sweep", SIX, "--out", out, "-j", "1"], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True)
        deadline = time.time() + 120
        while len(finished(out)) < 2 and time.time() < deadline and proc.poll() is None:
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)
        output = proc.communicate(timeout=60)[0]
        self.assertEqual(proc.returncode, 130, output)
        done = finished(out)
        self.assertGreaterEqual(len(done), 2, output)
        self.assertLess(len(done), 6, "the interrupt came before the end")
        stamps = {d: os.stat(os.path.join(out, "points", d, "metrics.json")).st_mtime_ns for d in done}
        self.assertEqual(glob.glob(os.path.join(out, "points", "*.partial")), [], "no half-written point is left")
        collected = gazelab("sweep", SIX, "--out", out, "--collect")
        self.assertEqual(collected.returncode, 0, collected.stderr)
        self.assertEqual([r["point"] for r in rows(out)], done, "--collect aggregates what has finished")
        self.assertIn(f"{len(done)} of 6 points finished", collected.stdout)

        again = gazelab("sweep", SIX, "--out", out, "-j", "2")
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn(f"{len(done)} of 6 points already complete", again.stdout)
        self.assertEqual(len(finished(out)), 6)
        for d, stamp in stamps.items():
            self.assertEqual(os.stat(os.path.join(out, "points", d, "metrics.json")).st_mtime_ns, stamp,
                             f"{d} was complete and must not run again")
        self.assertEqual(len(rows(out)), 6)
        # Every point is a whole run (1.5 s at 30 Hz: 45 frames), none the shorter run an interrupt leaves.
        self.assertEqual({r["tracking.frames"] for r in rows(out)}, {"45"})

    def test_twin_a_point_without_metrics_runs_again(self):
        out = os.path.join(self.tmp, "six")
        self.assertEqual(gazelab("sweep", SIX, "--out", out, "-j", "2").returncode, 0)
        os.remove(os.path.join(out, "points", "p003", "metrics.json"))
        stamp = os.stat(os.path.join(out, "points", "p000", "metrics.json")).st_mtime_ns
        again = gazelab("sweep", SIX, "--out", out)
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        self.assertIn("5 of 6 points already complete", again.stdout)
        self.assertTrue(os.path.isfile(os.path.join(out, "points", "p003", "metrics.json")))
        self.assertEqual(os.stat(os.path.join(out, "points", "p000", "metrics.json")).st_mtime_ns, stamp)

    def test_another_sweep_in_the_same_folder_is_refused(self):
        out = os.path.join(self.tmp, "six")
        self.assertEqual(gazelab("sweep", SIX, "--out", out, "-j", "2").returncode, 0)
        other = os.path.join(self.tmp, "other.yaml")
        with open(SIX) as f:
            text = f.read().replace("seeds: [1, 2]", "seeds: [1, 3]")
        with open(other, "w") as f:
            f.write(text.replace("scenario: base.yaml", f"scenario: {DATA}/base.yaml"))
        p = gazelab("sweep", other, "--out", out)
        self.assertEqual(p.returncode, 2)
        self.assertIn(f"{out}: --out: holds another sweep's points", p.stderr)

    def test_bad_sweeps_name_file_line_and_key(self):
        cases = [("axes:\n  tracker.noise_px: [0.5, -1]\n", 3, "axes.tracker.noise_px", "p001 (tracker.noise_px = -1)"),
                 ("axes:\n  tracker.nois_px: [1]\n", 3, "axes.tracker.nois_px", "unknown key"),
                 ("axes:\n  latency: {from: 0, to: 0.1}\n", 3, "axes.latency", "one of steps or step"),
                 ("axes:\n  latency: [0]\nfigures: [tracking.meen]\n", 4, "figures", "no metric provides"),
                 ("seeds: -2\n", 2, "seeds", "at least 1"),
                 ("axes:\n  latency: [0.1, 0.10]\n", 3, "axes.latency", "the value 0.10 comes twice"),
                 ("set: {latency: 0.1}\naxes:\n  latency: [0, 0.1]\n", 4, "axes.latency", "also set under set:"),
                 ("set: {distractor.speed: 1}\naxes:\n  distractor: [1]\n", 4, "axes.distractor",
                  "would replace distractor.speed under set:"),
                 ("axes:\n  distractor.speed: [0.1]\n  distractor: [1]\n", 4, "axes.distractor",
                  "overlaps the axis distractor.speed"),
                 ("seeds: [1, 2, 1]\n", 2, "seeds", "seed 1 comes twice"),
                 ("axes:\n  latency: [0]\nfollow:\n  distractor.speed: latncy\n", 5, "follow.distractor.speed",
                  "'latncy' is not an axis"),
                 ("axes:\n  latency: [0]\nfollow:\n  latency: latency\n", 5, "follow.latency", "also an axis"),
                 ("set: {distractor.speed: 1}\naxes:\n  latency: [0]\nfollow:\n  distractor.speed: latency\n", 6,
                  "follow.distractor.speed", "also set under set:"),
                 ("axes:\n  distractor.speed: [0.1]\nfollow:\n  distractor: distractor.speed\n", 5, "follow.distractor",
                  "overlaps the axis distractor.speed"),
                 ("set: {distractor.speed: 1}\naxes:\n  latency: [0]\nfollow:\n  distractor: latency\n", 6,
                  "follow.distractor", "would replace distractor.speed under set:"),
                 ("axes:\n  latency: [0]\nfollow:\n  distractor.speed: latency\n  distractor.speed: latency\n", 6,
                  "follow.distractor.speed", "follows twice"),
                 # 0.1 is a noise the axis takes, but no distance the followed key takes: the error is the follower's.
                 ("axes:\n  tracker.noise_px: [1, 0.1]\nfollow:\n  distractor.distance: tracker.noise_px\n", 5,
                  "follow.distractor.distance", "p001 (tracker.noise_px = 0.1)")]
        for i, (body, line, key, words) in enumerate(cases):
            with self.subTest(body=body):
                path = os.path.join(self.tmp, f"bad{i}.yaml")
                with open(path, "w") as f:
                    f.write(f"scenario: {DATA}/base.yaml\n" + body)
                p = gazelab("sweep", path, "--out", os.path.join(self.tmp, f"o{i}"))
                self.assertEqual(p.returncode, 2, p.stderr)
                self.assertIn(f"{path}:{line}: {key}: ", p.stderr)
                self.assertIn(words, p.stderr)
                self.assertFalse(os.path.exists(os.path.join(self.tmp, f"o{i}")), "nothing is written")

    def test_a_key_that_follows_an_axis_takes_its_value_at_every_point(self):
        # Two keys set to the same value at each point (axes zipped, not multiplied): ptz_person_speeds' camera speed.
        body = "axes:\n  tracker.noise_px: [0.5, 3.0]\nfollow:\n  distractor.speed: tracker.noise_px\n"
        speeds = {}
        for follow in (True, False):
            path = os.path.join(self.tmp, f"follow{follow}.yaml")
            with open(path, "w") as f:
                f.write(f"scenario: {DATA}/base.yaml\n" + (body if follow else body[:body.index("follow:")]))
            out = os.path.join(self.tmp, f"f{follow}")
            p = gazelab("sweep", path, "--out", out, "-j", "2")
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            self.assertEqual([r["tracker.noise_px"] for r in rows(out)], ["0.5", "3.0"], "still two points")
            speeds[follow] = []
            for name in ("p000", "p001"):
                with open(os.path.join(out, "points", name, "scenario.yaml")) as f:
                    speeds[follow].append(yaml.safe_load(f)["distractor"]["speed"])
        self.assertEqual(speeds[True], [0.5, 3.0])
        self.assertEqual(speeds[False], [0.4, 0.4], "the twin: without follow: the distractor's default speed")
        p = gazelab("sweep", os.path.join(self.tmp, "followTrue.yaml"), "--dry-run")
        self.assertIn("p001  tracker.noise_px=3.0  distractor.speed=3.0\n", p.stdout)
        p = gazelab("sweep", os.path.join(self.tmp, "followFalse.yaml"), "--dry-run")
        self.assertIn("p001  tracker.noise_px=3.0\n", p.stdout)

    def test_every_shipped_sweep_loads(self):
        root = os.path.join(DATA, "..", "..", "..")
        counts = {"uc9_face_di": 9, "uc9_pendulum_latency": 6, "ptz_gain": 32, "uc9_face_corpus": 9, "uc9_face_lighting": 3,
                  "ptz_person_speeds": 3}
        for path in sorted(glob.glob(os.path.join(root, "sweeps", "*.yaml"))):
            name = os.path.splitext(os.path.basename(path))[0]
            with self.subTest(sweep=name):
                p = gazelab("sweep", path, "--dry-run")
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertIn(f"({name}, {counts[name]} points of ", p.stdout)
                self.assertEqual(p.stdout.count("\n  p"), counts[name])
        self.assertEqual(len(glob.glob(os.path.join(root, "sweeps", "*.yaml"))), len(counts))

    def test_ranges_give_their_values(self):
        path = os.path.join(self.tmp, "range.yaml")
        with open(path, "w") as f:
            f.write(f"scenario: {DATA}/base.yaml\nset: {{duration: 0.2}}\naxes:\n  latency: {{from: 0, to: 0.1, steps: 3}}\n"
                    "  tracker.noise_px: {from: 2, to: 1, step: 0.5}\n")
        out = os.path.join(self.tmp, "range")
        p = gazelab("sweep", path, "--out", out, "-j", "2")
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertEqual([(r["latency"], r["tracker.noise_px"]) for r in rows(out)],
                         [(a, b) for a in ("0", "0.05", "0.1") for b in ("2", "1.5", "1")])


if __name__ == "__main__":
    unittest.main()
