"""scripts/report/figures.py (a run's figures by dotted path) and scripts/report/sweep.py (a sweep's sweep.csv and
report) on synthetic sweep folders: points.json and hand-written metrics.json files, no binary.

Each behaviour has its twin where one can be had: the partial point that is left out appears once it finishes, the
heat map drawn over two axes is not drawn over one, the byte comparison that ignores wall-clock figures and key
order does see a simulated figure change."""

import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
SCRIPT = os.path.join(ROOT, "scripts", "report", "sweep.py")
sys.path.insert(0, os.path.join(ROOT, "scripts", "report"))
import sweep  # noqa: E402
from figures import WALL_CLOCK, figure, flatten  # noqa: E402

NAN = float("nan")

# One run's metrics as report.py writes them: nested blocks, a list, NaN, null, a bool, a string, wall-clock figures.
RUN = {
    "run": "p000", "scenario": "uc9_pendulum",
    "tracking": {"frames": 45, "lost": 1, "precision_5px": 0.84},
    "step_response": {"from_t": 0.5, "visual_error_px": {"settling_time": NAN, "overshoot_pct": 12.5}},
    "oscillation": {"gain": 0.9, "signal": "gaze (neck + left eye pan) against target direction, deg"},
    "stability": {"lost": False, "scenario": "nested names are figures"},
    "learning": {"jacobian_error_at_steps": {"10": 0.5, "200": None}},
    "saccades": [{"start": 0.3, "amplitude": 7.9}, {"start": 1.2, "amplitude": -3.0}],
    "replay": {"ms_per_frame": 4.2, "frames": 10},
    "timing": {"setup_wall_s": 0.8, "loop": {"render_wall_s": 1.5}, "wall": 2.0},
    "real_time_factor": 3.38,
    "loop_real_time_factor": 4.1,
}


def reordered(obj):
    """The same JSON object with every object's keys in reverse order."""
    if isinstance(obj, dict):
        return {k: reordered(obj[k]) for k in reversed(list(obj))}
    if isinstance(obj, list):
        return [reordered(v) for v in obj]
    return obj


def write_json(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        json.dump(data, f, indent=2)


def make_sweep(out, axes, points, figures=(), folders=None):
    """points: [(values, metrics or None)] in index order; a point with metrics None has no folder. folders:
    name -> folder name under points/ (p001.partial) for points whose folder is not their name."""
    plan = {"sweep": "test", "file": "/abs/sweeps/test.yaml", "scenario": "/abs/scenarios/uc9_pendulum.yaml",
            "axes": list(axes), "figures": list(figures), "points": []}
    for i, (values, metrics) in enumerate(points):
        name = f"p{i:03d}"
        plan["points"].append({"index": i, "name": name, "values": values})
        if metrics is not None:
            write_json(os.path.join(out, "points", (folders or {}).get(name, name), "metrics.json"), metrics)
    write_json(os.path.join(out, "points.json"), plan)
    return plan


def simulated(latency, kp, seed=1, rtf=3.0):
    """A run's metrics that depend on the point's values; real_time_factor and the wall times as given."""
    return {"run": "p", "scenario": "s",
            "tracking": {"frames": 45, "mean": 10 * latency + kp + 0.01 * seed, "precision_5px": 1 - latency},
            "step_response": {"visual_error_px": {"settling_time": NAN if latency > 0.05 else latency + kp}},
            "stability": {"lost": latency > 0.05}, "saccades": [{}] * seed,
            "real_time_factor": rtf, "timing": {"setup_wall_s": rtf / 10}}


def grid(latencies, kps, seeds=None):
    """The points of a full grid, each finished, with simulated metrics."""
    return [({"latency": L, "controller.kp": k, **({"seed": s} if seeds else {})}, simulated(L, k, s or 1))
            for L in latencies for k in kps for s in (seeds or [None])]


def run(out, *args, hash_seed=None):
    """sweep.py OUT ARGS in a process of its own (hash_seed: its PYTHONHASHSEED, which orders its sets)."""
    env = dict(os.environ, **({"PYTHONHASHSEED": str(hash_seed)} if hash_seed is not None else {}))
    return subprocess.run([sys.executable, SCRIPT, out, *args], capture_output=True, text=True, env=env)


def read(path, mode="r"):
    with open(path, mode) as f:
        return f.read()


class Flatten(unittest.TestCase):
    def setUp(self):
        self.flat = flatten(RUN)

    def test_nested_blocks_join_their_keys_with_dots(self):
        self.assertEqual(self.flat["tracking.precision_5px"], 0.84)
        self.assertEqual(self.flat["step_response.visual_error_px.overshoot_pct"], 12.5)
        self.assertEqual(self.flat["learning.jacobian_error_at_steps.10"], 0.5)
        # Twin: no block itself, nor a leaf under its bare key.
        for key in ("tracking", "step_response", "step_response.visual_error_px", "precision_5px", "overshoot_pct"):
            self.assertNotIn(key, self.flat)

    def test_a_list_becomes_its_count(self):
        self.assertEqual(self.flat["saccades.count"], 2)
        self.assertEqual(flatten({"saccades": []}), {"saccades.count": 0})
        # Twin: the list's items are no figures.
        self.assertFalse([k for k in self.flat if k.startswith("saccades.") and k != "saccades.count"])
        self.assertNotIn("saccades", self.flat)

    def test_values_keep_their_types(self):
        self.assertIs(type(self.flat["tracking.frames"]), int)
        self.assertIs(type(self.flat["tracking.precision_5px"]), float)
        self.assertTrue(math.isnan(self.flat["step_response.visual_error_px.settling_time"]))
        self.assertIs(self.flat["stability.lost"], False)  # a bool, not 0
        self.assertIsNone(self.flat["learning.jacobian_error_at_steps.200"])
        self.assertEqual(self.flat["oscillation.signal"], RUN["oscillation"]["signal"])

    def test_the_run_names_at_the_top_are_dropped(self):
        self.assertNotIn("run", self.flat)
        self.assertNotIn("scenario", self.flat)
        # Twin: a nested key of the same name is a figure.
        self.assertEqual(self.flat["stability.scenario"], "nested names are figures")

    def test_wall_clock_figures_are_dropped_at_any_depth(self):
        for key in ("real_time_factor", "loop_real_time_factor", "replay.ms_per_frame", "timing.setup_wall_s",
                    "timing.loop.render_wall_s"):
            self.assertNotIn(key, self.flat)
        self.assertFalse([k for k in self.flat if k.endswith(WALL_CLOCK)])
        # Twin: the rule is the key's ending, so their simulated neighbours stay.
        self.assertEqual(self.flat["replay.frames"], 10)
        self.assertEqual(self.flat["timing.wall"], 2.0)

    def test_the_whole_set(self):
        self.assertEqual(sorted(self.flat), [
            "learning.jacobian_error_at_steps.10", "learning.jacobian_error_at_steps.200", "oscillation.gain",
            "oscillation.signal", "replay.frames", "saccades.count", "stability.lost", "stability.scenario",
            "step_response.from_t", "step_response.visual_error_px.overshoot_pct",
            "step_response.visual_error_px.settling_time", "timing.wall", "tracking.frames", "tracking.lost",
            "tracking.precision_5px"])

    def test_key_order_does_not_matter(self):
        self.assertEqual(sorted(flatten(reordered(RUN)).items(), key=str), sorted(self.flat.items(), key=str))


class Figure(unittest.TestCase):
    def test_a_leaf_by_its_dotted_path(self):
        self.assertEqual(figure(RUN, "tracking.precision_5px"), 0.84)
        self.assertEqual(figure(RUN, "step_response.visual_error_px.overshoot_pct"), 12.5)
        self.assertEqual(figure(RUN, "saccades.count"), 2)
        self.assertIs(figure(RUN, "stability.lost"), False)
        self.assertIsNone(figure(RUN, "learning.jacobian_error_at_steps.200"))

    def test_the_same_answer_as_flatten_for_every_figure(self):
        for key, value in flatten(RUN).items():
            got = figure(RUN, key)
            self.assertTrue(got == value or (got != got and value != value), key)

    def test_what_the_run_does_not_provide_raises_key_error(self):
        for path in ("tracking.mean", "nose.left.within_4px", "tracking", "saccades", "saccades.0.start", "run",
                     "real_time_factor", "timing.setup_wall_s"):
            with self.subTest(path=path), self.assertRaises(KeyError):
                figure(RUN, path)


class Csv(unittest.TestCase):
    AXES = ["latency", "controller.kp", "controller.vor"]
    POINTS = [
        ({"latency": 0.0, "controller.kp": 0.1, "controller.vor": False},
         {"run": "p000", "scenario": "s", "tracking": {"frames": 45, "precision_5px": 0.5},
          "stability": {"lost": False}, "oscillation": {"signal": "gaze", "gain": 1.25}, "saccades": [{"start": 0.3}],
          "real_time_factor": 3.1}),
        ({"latency": 0.04, "controller.kp": 0.1, "controller.vor": True},
         {"run": "p001", "scenario": "s", "tracking": {"frames": 45, "precision_5px": 0.1}, "stability": {"lost": True},
          "oscillation": {"signal": "gaze", "gain": NAN}, "saccades": [],
          "step_response": {"visual_error_px": {"settling_time": None}}, "real_time_factor": 2.9}),
        ({"latency": 0.0, "controller.kp": 2, "controller.vor": "auto"},
         {"run": "p002", "scenario": "s", "tracking": {"frames": 44, "precision_5px": 1e-05},
          "oscillation": {"signal": "gaze", "gain": 2.5}, "saccades": [{}, {}], "real_time_factor": 3.0}),
    ]
    EXPECTED = ("point,latency,controller.kp,controller.vor,oscillation.gain,saccades.count,stability.lost,"
                "step_response.visual_error_px.settling_time,tracking.frames,tracking.precision_5px\n"
                "p000,0.0,0.1,false,1.25,1,false,,45,0.5\n"
                "p001,0.04,0.1,true,nan,0,true,,45,0.1\n"
                "p002,0.0,2,auto,2.5,2,,,44,1e-05\n")

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="gazelab-sweep-")
        self.out = os.path.join(self.tmp.name, "out")

    def tearDown(self):
        self.tmp.cleanup()

    def test_exact_header_and_rows(self):
        plan = make_sweep(self.out, self.AXES, self.POINTS)
        # The plan lists its points in any order: the rows follow their index.
        plan["points"].reverse()
        write_json(os.path.join(self.out, "points.json"), plan)
        r = run(self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(read(os.path.join(self.out, "sweep.csv")), self.EXPECTED)

    def test_same_inputs_give_the_same_bytes(self):
        make_sweep(self.out, self.AXES, self.POINTS)
        self.assertEqual(run(self.out, hash_seed=1).returncode, 0)
        first = read(os.path.join(self.out, "sweep.csv"), "rb")
        self.assertEqual(run(self.out, hash_seed=2).returncode, 0)
        self.assertEqual(read(os.path.join(self.out, "sweep.csv"), "rb"), first)

    def test_neither_key_order_nor_wall_clock_figures_change_the_bytes(self):
        other = os.path.join(self.tmp.name, "other")
        make_sweep(self.out, ["latency", "controller.kp"], grid([0.0, 0.04], [0.1, 0.2]))
        # Elsewhere, slower, and written by something that orders keys differently.
        make_sweep(other, ["latency", "controller.kp"],
                   [(v, reordered({**m, "real_time_factor": 0.5, "timing": {"setup_wall_s": 9.0},
                                   "replay": {"ms_per_frame": 40.0}}))
                    for v, m in grid([0.0, 0.04], [0.1, 0.2])])
        sweep.collect(self.out)
        sweep.collect(other)
        mine = read(os.path.join(self.out, "sweep.csv"), "rb")
        self.assertEqual(read(os.path.join(other, "sweep.csv"), "rb"), mine)
        self.assertNotIn(b"real_time_factor", mine)
        self.assertNotIn(b"wall_s", mine)
        # Twin: a simulated figure that changes does change the bytes.
        points = grid([0.0, 0.04], [0.1, 0.2])
        points[3][1]["tracking"]["frames"] = 44
        make_sweep(other, ["latency", "controller.kp"], points)
        sweep.collect(other)
        self.assertNotEqual(read(os.path.join(other, "sweep.csv"), "rb"), mine)

    def test_nothing_partial_is_left_behind(self):
        make_sweep(self.out, ["latency", "controller.kp"], grid([0.0, 0.04], [0.1, 0.2]))
        sweep.collect(self.out)
        left = [os.path.join(d, f) for d, _, files in os.walk(self.out) for f in files if f.endswith(".partial")]
        self.assertEqual(left, [])


class Unfinished(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="gazelab-sweep-")
        self.out = os.path.join(self.tmp.name, "out")
        self.points = grid([0.0, 0.04], [0.1, 0.2])
        # p001 still running (its metrics already there), p002 interrupted before its metrics, p003 finished.
        make_sweep(self.out, ["latency", "controller.kp"], self.points, folders={"p001": "p001.partial"})
        os.remove(os.path.join(self.out, "points", "p002", "metrics.json"))
        with open(os.path.join(self.out, "points", "p002", "log.csv"), "w") as f:
            f.write("t\n0.0\n")

    def tearDown(self):
        self.tmp.cleanup()

    def rows(self):
        return [line.split(",")[0] for line in read(os.path.join(self.out, "sweep.csv")).splitlines()[1:]]

    def test_unfinished_points_are_left_out_and_named(self):
        r = run(self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.rows(), ["p000", "p003"])
        out = self.out
        self.assertEqual(r.stdout, f"sweep: 2 of 4 points finished; sweep.csv: {out}/sweep.csv; "
                                   f"report: {out}/sweep.html\nmissing: p001, p002\n")
        self.assertIn("not finished", read(os.path.join(self.out, "sweep.html")))

    def test_twin_once_they_finish_they_are_in(self):
        points = os.path.join(self.out, "points")
        os.rename(os.path.join(points, "p001.partial"), os.path.join(points, "p001"))
        write_json(os.path.join(points, "p002", "metrics.json"), self.points[2][1])
        r = run(self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.rows(), ["p000", "p001", "p002", "p003"])
        self.assertTrue(r.stdout.startswith("sweep: 4 of 4 points finished;"))
        self.assertNotIn("missing", r.stdout)

    def test_quiet_prints_nothing(self):
        r = run(self.out, "--quiet")
        self.assertEqual((r.returncode, r.stdout), (0, ""))
        self.assertTrue(os.path.exists(os.path.join(self.out, "sweep.csv")))


class Pictures(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="gazelab-sweep-")
        self.out = os.path.join(self.tmp.name, "out")

    def tearDown(self):
        self.tmp.cleanup()

    def pngs(self):
        return sorted(os.listdir(os.path.join(self.out, "sweep_report")))

    def test_two_axes_give_heat_maps(self):
        make_sweep(self.out, ["latency", "controller.kp"], grid([0.0, 0.04, 0.08], [0.1, 0.2]))
        sweep.collect(self.out)
        pngs = self.pngs()
        self.assertIn("against_latency.png", pngs)
        self.assertIn("against_controller.kp.png", pngs)
        self.assertIn("heat_tracking.mean.png", pngs)
        self.assertIn("heat_step_response.visual_error_px.settling_time.png", pngs)
        self.assertIn("sweep_report/heat_tracking.mean.png", read(os.path.join(self.out, "sweep.html")))

    def test_twin_one_axis_gives_none(self):
        make_sweep(self.out, ["latency"], [({"latency": L}, simulated(L, 0.1)) for L in (0.0, 0.04, 0.08)])
        sweep.collect(self.out)
        self.assertEqual(self.pngs(), ["against_latency.png"])

    def test_seeds_are_averaged_not_an_axis_of_their_own(self):
        make_sweep(self.out, ["latency", "seed"], [({"latency": L, "seed": s}, simulated(L, 0.1, s))
                                                   for L in (0.0, 0.04) for s in (1, 2, 3)])
        sweep.collect(self.out)
        self.assertEqual(self.pngs(), ["against_latency.png"])  # neither against seed nor a heat map
        # Twin: with two axes besides the seed, the heat maps (means over the seeds) are there.
        make_sweep(self.out, ["latency", "controller.kp", "seed"], grid([0.0, 0.04], [0.1, 0.2], seeds=[1, 2]))
        sweep.collect(self.out)
        self.assertIn("heat_tracking.mean.png", self.pngs())
        self.assertNotIn("against_seed.png", self.pngs())

    def test_plotted_figures_vary_and_are_numbers(self):
        make_sweep(self.out, ["latency", "controller.kp"], grid([0.0, 0.04], [0.1, 0.2]))
        plan = sweep.load_plan(self.out)
        finished = sweep.load_points(self.out, plan)
        names, absent, varied = sweep.plotted_figures(plan, finished)
        # tracking.frames and saccades.count are constant, stability.lost is a bool.
        self.assertEqual(names, ["step_response.visual_error_px.settling_time", "tracking.mean",
                                 "tracking.precision_5px"])
        self.assertEqual((absent, varied), ([], 3))
        plan["figures"] = ["tracking.frames", "nose.left.within_4px"]
        self.assertEqual(sweep.plotted_figures(plan, finished), (["tracking.frames"], ["nose.left.within_4px"], 1))

    def test_at_most_24_figures_are_plotted_and_the_page_says_so(self):
        make_sweep(self.out, ["latency"], [({"latency": L}, {"block": {f"f{i:02d}": L * i for i in range(1, 31)}})
                                           for L in (1.0, 2.0)])
        sweep.collect(self.out)
        page = read(os.path.join(self.out, "sweep.html"))
        self.assertIn("30 figures vary across the points; the first 24", page)
        self.assertEqual(len(read(os.path.join(self.out, "sweep.csv")).splitlines()[0].split(",")), 2 + 30)


class BadPlan(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="gazelab-sweep-")
        self.out = os.path.join(self.tmp.name, "out")
        self.plan = make_sweep(self.out, ["latency"], [({"latency": L}, simulated(L, 0.1)) for L in (0.0, 0.04)])
        self.path = os.path.join(self.out, "points.json")

    def tearDown(self):
        self.tmp.cleanup()

    def fails(self, *words):
        r = run(self.out)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn(self.path, r.stderr)
        for w in words:
            self.assertIn(w, r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.out, "sweep.csv")))

    def test_twin_the_plan_as_written_is_collected(self):
        self.assertEqual(run(self.out).returncode, 0)

    def test_no_points_json(self):
        os.remove(self.path)
        self.fails("no such file")

    def test_not_json(self):
        with open(self.path, "w") as f:
            f.write("{\"sweep\": ")
        self.fails("JSON")

    def test_a_key_missing(self):
        for drop in ("axes", "points", "sweep"):
            with self.subTest(key=drop):
                write_json(self.path, {k: v for k, v in self.plan.items() if k != drop})
                self.fails(f"'{drop}'")

    def test_a_point_missing_a_key_or_an_axis_value(self):
        for point, key in ((self.plan["points"][1], "name"), (self.plan["points"][1]["values"], "latency")):
            with self.subTest(key=key):
                saved = point.pop(key)
                write_json(self.path, self.plan)
                self.fails(f"'{key}'")
                point[key] = saved


if __name__ == "__main__":
    unittest.main()
