"""report.html from real uc9_step and uc9_pendulum runs: every picture it references exists and is a valid PNG,
and its metrics table shows the numbers of metrics.json. Needs GAZELAB_BINARY (set by ctest).
HeadDescription needs no binary: synthetic run folders show that head.json decides which columns are read.
LearningMetrics needs none either: the Babybot's learning figures from synthetic logs."""

import html.parser
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
BINARY = os.environ.get("GAZELAB_BINARY", os.path.join(ROOT, "build", "gazelab"))
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
REPORT = os.path.join(ROOT, "scripts", "report", "report.py")
sys.path.insert(0, os.path.join(ROOT, "scripts", "report"))
from head import Head  # noqa: E402


class ReportPage(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.images, self.cells, self.links = [], {}, []
        self._metric = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "img":
            self.images.append(a["src"])
        elif tag == "a":
            self.links.append(a.get("href"))
        elif tag == "td" and "data-metric" in a:
            self._metric = a["data-metric"]
            self.cells.setdefault(self._metric, []).append("")

    def handle_endtag(self, tag):
        if tag == "td":
            self._metric = None

    def handle_data(self, data):
        if self._metric:
            self.cells[self._metric][-1] += data.strip()


def lookup(metrics, dotted):
    """'step_response.visual_error_px.rise_time' -> the value in metrics.json."""
    node = metrics
    for part in dotted.split("."):
        node = node[part]
    return node


class Report(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="gazelab-report-")
        cls.runs = {}
        for name in ("uc9_step", "uc9_pendulum"):
            out = os.path.join(cls.tmp, name)
            subprocess.run([BINARY, "run", os.path.join(ROOT, "scenarios", name + ".yaml"), "--out", out],
                           check=True, capture_output=True)
            cls.runs[name] = out

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def check_page(self, folder, pictures):
        page = ReportPage()
        with open(os.path.join(folder, "report.html")) as f:
            page.feed(f.read())
        self.assertEqual(sorted(os.path.basename(p) for p in page.images), sorted(pictures))
        for src in page.images:
            path = os.path.join(folder, src)
            with open(path, "rb") as f:
                self.assertEqual(f.read(8), PNG_SIGNATURE, src)
            self.assertGreater(plt.imread(path).shape[0], 100, src)
        return page

    def test_each_run_has_every_picture_and_the_metrics_of_metrics_json(self):
        for name, folder in self.runs.items():
            with self.subTest(run=name):
                # No main sequence: at 30 Hz neither run makes a movement the log resolves as a saccade.
                page = self.check_page(folder, ["deviations.png", "reliabilities.png", "saliency.png",
                                                "truth_estimate.png"])
                self.assertIn("video.avi", [os.path.basename(h) for h in page.links if h])
                metrics = json.load(open(os.path.join(folder, "metrics.json")))
                # Step figures only for the step; the pendulum has its oscillation and the gaze figures instead.
                self.assertEqual("step_response" in metrics, name == "uc9_step")
                self.assertEqual("oscillation" in metrics, name == "uc9_pendulum")
                self.assertIn("gaze", metrics)
                self.assertIn("tracking", metrics)
                if name == "uc9_pendulum":
                    self.assertIn("oscillation", metrics)
                    # The scenario's own pursuit bound, derived there from the step response with the efference
                    # copy (uc9_pendulum.yaml).
                    self.assertGreaterEqual(metrics["oscillation"]["gain"], 0.64)
                checked = 0
                for key, cells in page.cells.items():
                    if key.startswith("saccades"):
                        continue
                    want = lookup(metrics, key)
                    if isinstance(want, (int, float)) and not isinstance(want, bool):
                        shown = float(cells[0])
                        if math.isnan(want):
                            self.assertTrue(math.isnan(shown), key)
                        else:
                            self.assertAlmostEqual(shown, want, delta=1e-3 * max(1.0, abs(want)), msg=key)
                        checked += 1
                self.assertGreater(checked, 15)
                # The step settles, past the paper's overshoot at the end of the move (uc9_step is the paper
                # preset): the report's numbers are the controller's, not placeholders.
                if name == "uc9_step":
                    step = metrics["step_response"]["visual_error_px"]
                    self.assertLess(step["settling_time"], 4.0)
                    self.assertGreater(step["overshoot_pct"], 5.0 / 75.0 * 100)

    def test_two_runs_overlay_into_one_page(self):
        out = os.path.join(self.tmp, "compare")
        subprocess.run([BINARY, "report", self.runs["uc9_step"], self.runs["uc9_pendulum"], "--out", out],
                       check=True, capture_output=True)
        page = self.check_page(out, ["deviations.png", "reliabilities.png", "truth_estimate.png"])
        metrics = json.load(open(os.path.join(out, "metrics.json")))
        self.assertEqual(len(metrics), 2)
        self.assertEqual(len(page.cells["tracking.mean"]), 2)  # one column per run

    def test_the_summary_shows_the_scenarios_expectations_and_the_overlay_what_differs(self):
        with open(os.path.join(self.runs["uc9_pendulum"], "report.html")) as f:
            page = f.read()
        summary = page[page.index("<h2>Summary</h2>"):page.index("<h2>Scenario</h2>")]
        metrics = json.load(open(os.path.join(self.runs["uc9_pendulum"], "metrics.json")))
        for figure in ("oscillation.gain", "oscillation.phase_deg", "tracking.frames"):  # uc9_pendulum's expect:
            self.assertIn(f"<td>{figure}</td>", summary)
        self.assertIn(f"{metrics['oscillation']['gain']:.4g}", summary)
        self.assertNotIn("step_response", summary)
        out = os.path.join(self.tmp, "compare_settings")
        subprocess.run([BINARY, "report", self.runs["uc9_step"], self.runs["uc9_pendulum"], "--out", out],
                       check=True, capture_output=True)
        with open(os.path.join(out, "report.html")) as f:
            page = f.read()
        table = page[page.index("<table id='differences'>"):]
        table = table[:table.index("</table>")]
        self.assertIn("<td>stimulus.type</td><td><code>&quot;step&quot;</code></td><td><code>&quot;pendulum&quot;"
                      "</code></td>", table)
        self.assertNotIn("<td>head</td>", table)  # both run the uc9: no row for what they share

    def test_the_scenario_table_gives_each_cameras_focal_length_and_the_heads_note_on_it(self):
        # uc9's lens: 100 deg diagonal, fovy 71.13 deg, f = 60 / tan(35.57 deg) = 83.9 px at 160x120, and the head's
        # note that the paper's own figures would mean 114 px (issue 11: the conflict stated in the report).
        with open(os.path.join(self.runs["uc9_pendulum"], "report.html")) as f:
            page = f.read()
        scenario = page[page.index("<h2>Scenario</h2>"):page.index("<h2>Metrics</h2>")]
        row = scenario[scenario.index("<td>lenses</td>"):]
        row = row[:row.index("</tr>")]
        for camera in ("left_eye", "right_eye"):
            self.assertIn(f"{camera}: 160x120, fovy 71.1 deg, f = 83.9 px (", row)
        self.assertIn("would mean f = 114 px", html.unescape(row))

    def test_an_overlay_gives_each_run_one_colour_in_every_panel(self):
        import report  # noqa: E402 (scripts/report, on the path above)
        runs = [report.Run(self.runs["uc9_step"]), report.Run(self.runs["uc9_pendulum"])]
        drawn = []
        saved = report._save
        report._save = lambda fig, path: drawn.append(fig)
        try:
            report.plot_deviations(runs, "deviations.png")
            report.plot_truth_estimate(runs, "truth_estimate.png")
            report.plot_reliabilities(runs, "reliabilities.png")
        finally:
            report._save = saved
        for fig in drawn:
            for ax in fig.axes:
                colours = {}
                for line in ax.lines:
                    if line.get_transform() is not ax.transData:
                        continue  # a guide (the zero line)
                    run = 1 if "(uc9_pendulum" in line.get_label() else 0
                    colours.setdefault(run, set()).add(line.get_color())
                self.assertEqual(sorted(colours), [0, 1], ax.get_title())
                self.assertEqual(colours, {0: {"C0"}, 1: {"C1"}}, ax.get_title())
            plt.close(fig)

    def test_an_empty_panel_is_found(self):
        # The check every shipped report passes (test_shipped_suite.py), and its twin: it flags a panel with only
        # a guide line or only NaN.
        import report  # noqa: E402
        fig, (a, b, c) = plt.subplots(3, 1)
        a.plot([0, 1], [2, 3])
        b.axhline(0)
        c.plot([0, 1], [math.nan, math.nan])
        for ax, title in ((a, "data"), (b, "guide"), (c, "nan")):
            ax.set_title(title)
        self.assertEqual(report.empty_panels(fig), ["guide", "nan"])
        plt.close(fig)

    def test_the_default_scenarios_run_folder_is_small(self):
        # uc9_pendulum as the README runs it (video, report; frames on request): at most 3 MB.
        def size(folder):
            return sum(os.path.getsize(os.path.join(d, f)) for d, _, files in os.walk(folder) for f in files)
        self.assertLessEqual(size(self.runs["uc9_pendulum"]), 3 * 1024 * 1024)
        # The twin: with its frames recorded (as it was by default) the same run is over the bound.
        out = os.path.join(self.tmp, "with_frames")
        subprocess.run([BINARY, "run", os.path.join(ROOT, "scenarios", "uc9_pendulum.yaml"), "--out", out,
                        "--no-report", "--set", "record.frames=true"], check=True, capture_output=True)
        self.assertGreater(size(out), 3 * 1024 * 1024)

    def test_report_of_a_folder_that_is_no_run_fails_clearly(self):
        p = subprocess.run([BINARY, "report", self.tmp], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("not a run folder", p.stderr)

    def test_report_of_a_killed_run_says_what_is_missing(self):
        # What a run killed mid-row leaves: no summary.json, no report, the last log row cut short.
        folder = os.path.join(self.tmp, "killed")
        shutil.copytree(self.runs["uc9_step"], folder)
        for name in ("summary.json", "metrics.json", "report.html"):
            os.remove(os.path.join(folder, name))
        with open(os.path.join(folder, "log.csv")) as f:
            lines = f.read().splitlines()
        with open(os.path.join(folder, "log.csv"), "w") as f:
            f.write("\n".join(lines[:-1]) + "\n" + lines[-1][: len(lines[-1]) // 2])
        p = subprocess.run([BINARY, "report", folder], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("incomplete: no summary.json: the run did not finish", p.stderr)
        self.assertIn(f"the last row of log.csv (line {len(lines)}) is cut short and left out", p.stderr)
        metrics = json.load(open(os.path.join(folder, "metrics.json")))
        self.assertEqual(len(metrics["incomplete"]), 2)
        self.assertIn(f"({len(lines) - 2} rows)", metrics["incomplete"][0])  # less the header and the cut row
        self.assertLessEqual(metrics["tracking"]["frames"], len(lines) - 2)
        with open(os.path.join(folder, "report.html")) as f:
            self.assertIn("id='incomplete'", f.read())
        # The twin: the complete run says nothing of the kind.
        complete = json.load(open(os.path.join(self.runs["uc9_step"], "metrics.json")))
        self.assertNotIn("incomplete", complete)
        with open(os.path.join(self.runs["uc9_step"], "report.html")) as f:
            self.assertNotIn("id='incomplete'", f.read())
        # A run killed before its first row leaves nothing to report: said, not an IndexError.
        with open(os.path.join(folder, "log.csv"), "w") as f:
            f.write(lines[0] + "\n")
        p = subprocess.run([BINARY, "report", folder], capture_output=True, text=True)
        self.assertEqual(p.returncode, 1)
        self.assertIn("log.csv: no complete row (the run was stopped before its first frame)", p.stderr)
        self.assertNotIn("Error", p.stderr)



PAN_TILT = {  # a 2-DoF pan-tilt camera on a post: no neck
    "name": "pan_tilt",
    "joints": [{"name": "pan", "part": "camera", "camera": "cam", "axis": "pan", "commands": ["position"],
                "lower_deg": -170.0, "upper_deg": 170.0, "actuator": "stepper"},
               {"name": "tilt", "part": "camera", "camera": "cam", "axis": "tilt", "commands": ["position"],
                "lower_deg": -30.0, "upper_deg": 90.0, "actuator": "stepper"}],
    "cameras": [{"name": "cam", "dominant": True, "log_prefix": "cam", "width": 320, "height": 240, "fps": 30.0,
                 "fovy_deg": 50.0, "projection": "pinhole"}],
}


def write_run(folder, columns, head=None, scenario=None):
    """A run folder as gazelab writes one: by default a partitioned controller following a pendulum (period 2 s), no
    cameras section in scenario.yaml (so the image size can only come from head.json)."""
    os.makedirs(folder)
    with open(os.path.join(folder, "scenario.yaml"), "w") as f:
        f.write(scenario or "name: synthetic\nstimulus: {type: pendulum, length: 0.9940}\nduration: 8\n"
                "controller_start: 0.5\ncontroller: {type: partitioned}\n")
    with open(os.path.join(folder, "log.csv"), "w") as f:
        f.write(",".join(columns) + "\n")
        for row in zip(*columns.values()):
            f.write(",".join("nan" if math.isnan(v) else f"{v:.6f}" for v in row) + "\n")
    if head:
        with open(os.path.join(folder, "head.json"), "w") as f:
            json.dump(head, f)


def pan_tilt_log():
    """The pan follows a target swinging 12.5 deg with gain 0.8, the tilt makes one 10 deg saccade at t = 4 s; the
    estimate is 3 px right and 4 px below the truth (5 px off), lost every tenth frame."""
    t = np.arange(0, 8, 1 / 30)
    w = math.sqrt(9.81 / 0.9940)
    target, pan = 12.5 * np.sin(w * t), 10.0 * np.sin(w * t - 0.3)
    fy = 0.5 * 240 / math.tan(math.radians(50.0) / 2)
    truth_x = 159.5 - fy * np.tan(np.radians(target - pan))  # retinal angle = target - gaze, left positive
    truth_y = np.full_like(t, 119.5)
    est_x, est_y = truth_x + 3, truth_y + 4
    est_x[::10] = est_y[::10] = math.nan
    # A tilt jump within one frame: 10 deg, as a 30 Hz log resolves only jumps over 9 deg as saccades.
    tilt = np.where(t >= 4.0, 10.0, 0.0)
    return {"t": t, "pan_cmd": pan, "pan_pos": pan, "tilt_cmd": tilt, "tilt_pos": tilt, "cam_truth_x": truth_x,
            "cam_truth_y": truth_y, "cam_est_x": est_x, "cam_est_y": est_y, "cam_gaze_err_deg": target - pan}


def report(folder):
    subprocess.run([sys.executable, REPORT, folder], check=True, capture_output=True)
    page = ReportPage()
    with open(os.path.join(folder, "report.html")) as f:
        page.feed(f.read())
    with open(os.path.join(folder, "metrics.json")) as f:
        return json.load(f), sorted(os.path.basename(p) for p in page.images)


class HeadDescription(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="gazelab-head-")
        self.addCleanup(shutil.rmtree, self.tmp, ignore_errors=True)

    def test_pan_tilt_head_is_reported_from_its_own_columns_without_neck_metrics(self):
        folder = os.path.join(self.tmp, "pan_tilt")
        write_run(folder, pan_tilt_log(), PAN_TILT)
        m, pictures = report(folder)
        frames = len(pan_tilt_log()["t"])
        self.assertEqual(m["tracking"]["frames"], frames)
        self.assertEqual(m["tracking"]["lost"], len(range(0, frames, 10)))
        self.assertAlmostEqual(m["tracking"]["mean"], 5.0, places=4)
        self.assertEqual((m["tracking"]["precision_2px"], m["tracking"]["precision_10px"]),
                         (0.0, 1 - len(range(0, frames, 10)) / frames))
        # Centred on 320x240 and angled with the head's fovy: the pan alone is the gaze, the target swings 12.5 deg.
        self.assertNotIn("step_response", m)  # a swing, no step
        self.assertEqual(sorted(m["gaze"]), ["eye_deviation_deg", "from_t", "visual_error_px"])
        self.assertAlmostEqual(m["oscillation"]["stimulus_amplitude"], 12.5, delta=0.01)
        self.assertAlmostEqual(m["oscillation"]["gain"], 0.8, delta=0.001)
        self.assertEqual(m["oscillation"]["signal"], "gaze (pan) against target direction, deg")
        self.assertEqual([(s["joint"], round(s["amplitude"])) for s in m["saccades"]], [("tilt", 10)])
        self.assertNotIn("neck", json.dumps(m))
        self.assertEqual(pictures, ["deviations.png", "main_sequence.png", "truth_estimate.png"])

    def test_a_camera_without_a_note_gets_its_lens_alone(self):
        head = Head({"name": "h", "cameras": [{"name": "cam", "fovy_deg": 90.0, "width": 320, "height": 240}]})
        self.assertEqual(head.lens_lines({}), ["cam: 320x240, fovy 90.0 deg, f = 120.0 px"])
        noted = Head({"name": "h", "cameras": [{"name": "cam", "fovy_deg": 90.0, "note": "a wide lens"}]})
        self.assertEqual(noted.lens_lines({"width": 160, "height": 120}),
                         ["cam: 160x120, fovy 90.0 deg, f = 60.0 px (a wide lens)"])

    def test_without_head_json_the_head_is_uc9_and_cam_columns_are_not_read(self):
        folder = os.path.join(self.tmp, "no_head_json")
        write_run(folder, pan_tilt_log())
        m, pictures = report(folder)
        for section in ("step_response", "oscillation", "gaze", "tracking"):
            self.assertNotIn(section, m)
        self.assertEqual(m["saccades"], [])
        self.assertEqual(pictures, [])

    def test_uc9_head_json_reports_as_the_uc9_fallback(self):
        log = pan_tilt_log()
        zero = np.zeros_like(log["t"])
        uc9 = {"t": log["t"], "neck_pan_cmd": 0.3 * log["pan_pos"], "neck_pan_pos": 0.3 * log["pan_pos"],
               "left_eye_pan_cmd": 0.7 * log["pan_pos"], "left_eye_pan_pos": 0.7 * log["pan_pos"],
               "left_eye_tilt_cmd": log["tilt_pos"], "left_eye_tilt_pos": log["tilt_pos"], "jaw_cmd": zero,
               "jaw_pos": zero}
        uc9.update({"left_" + k[4:]: v for k, v in log.items() if k.startswith("cam_")})
        eye = {"name": "left_eye", "dominant": True, "log_prefix": "left", "width": 160, "height": 120, "fps": 30.0,
               "fovy_deg": 71.1335, "projection": "pinhole"}
        described = {"name": "uc9", "cameras": [eye, dict(eye, name="right_eye", log_prefix="right", dominant=False)],
                     "joints": [{"name": n, "part": p, "camera": c, "axis": a} for n, p, c, a in (
                         ("neck_pan", "neck", None, "pan"), ("left_eye_pan", "camera", "left_eye", "pan"),
                         ("left_eye_tilt", "camera", "left_eye", "tilt"), ("jaw", "other", None, "other"))]}
        write_run(os.path.join(self.tmp, "fallback"), uc9)
        write_run(os.path.join(self.tmp, "described"), uc9, described)
        fallback, pictures = report(os.path.join(self.tmp, "fallback"))
        m, same_pictures = report(os.path.join(self.tmp, "described"))
        fallback["run"] = "described"
        self.assertEqual(json.dumps(m), json.dumps(fallback))
        self.assertEqual(pictures, same_pictures)
        self.assertEqual(sorted(m["gaze"]), ["eye_deviation_deg", "from_t", "neck_deviation_deg", "visual_error_px"])
        self.assertEqual(m["oscillation"]["signal"], "gaze (neck + left eye pan) against target direction, deg")

    def test_pan_chain_runs_from_the_world_to_the_dominant_camera(self):
        joints = [{"name": n, "part": p, "camera": c, "axis": a} for n, p, c, a in (
            ("right_pan", "camera", "right", "pan"), ("left_pan", "camera", "left", "pan"),
            ("eyes_pan", "eyes", None, "pan"), ("eyes_tilt", "eyes", None, "tilt"), ("neck_pan", "neck", None, "pan"))]
        head = Head({"name": "h", "joints": joints, "cameras": [{"name": "left"}, {"name": "right"}]})
        self.assertEqual(head.dominant["name"], "left")  # none marked dominant: the first
        self.assertEqual(head.pan_chain(), ["neck_pan", "eyes_pan", "left_pan"])
        self.assertEqual(head.gaze_joints(), ["left_pan", "eyes_pan", "eyes_tilt", "neck_pan"])
        self.assertIsNone(head.camera_joint("tilt"))


BABYBOT = {  # two eyes on a neck, the left dominant (the Babybot's, as head.json gives it)
    "name": "babybot",
    "joints": [{"name": n, "part": p, "camera": c, "axis": a} for n, p, c, a in (
        ("neck_pan", "neck", None, "pan"), ("eye_tilt", "eyes", None, "tilt"),
        ("right_eye_pan", "camera", "right_eye", "pan"), ("left_eye_pan", "camera", "left_eye", "pan"))],
    "cameras": [{"name": "left_eye", "dominant": True, "log_prefix": "left", "width": 256, "height": 256,
                 "fps": 25.0, "fovy_deg": 60.0, "projection": "logpolar"},
                {"name": "right_eye", "dominant": False, "log_prefix": "right", "width": 256, "height": 256,
                 "fps": 25.0, "fovy_deg": 60.0, "projection": "logpolar"}],
}
BABYBOT_SCENARIO = ("name: development\nstimulus: {type: toy}\nduration: 200\ncontroller_start: 1\n"
                    "controller: {type: sensorimotor, saccades: true, map_min_samples: 40, neck: true, "
                    "neck_map_min_samples: 20}\n")
DT = 0.04  # the Babybot's 25 Hz frames


def saccade_log(left_landing, right_landing, every=10):
    """One saccade trial every `every` frames for each eye: the gaze error 15 deg at onset, the trial's landing
    error 3 frames later (the figure the report reads), 0.5 deg after; each eye's map samples count its trials (its
    map fires at the 41st). The jacobian columns fall from 1 as C is learned."""
    n = every * len(left_landing) + 10
    t = np.arange(n) * DT
    cols = {"t": t, "left_eye_pan_pos": np.zeros(n), "right_eye_pan_pos": np.zeros(n), "neck_pan_pos": np.zeros(n)}
    for prefix, eye, landing in (("", "left", left_landing), ("right_", "right", right_landing)):
        onset, samples, err = np.zeros(n), np.zeros(n), np.full(n, 0.5)
        for k, x in enumerate(landing):
            i = every * k
            onset[i] = 1.0
            samples[i:] = k + 1
            samples[i] = k  # the trial's own sample comes after its onset
            err[i], err[i + 3] = 15.0, x
        cols.update({f"{prefix}saccade_onset": onset, f"{prefix}map_samples": samples, f"{eye}_gaze_err_deg": err,
                     f"{prefix}jacobian_samples": np.arange(n, dtype=float),
                     f"{prefix}jacobian_error": np.exp(-np.arange(n) / 50.0)})
    return cols


def neck_log(centring, pd_tau=1.0, map_tau=0.2, shifts=40, before=2, every=75, jump=10.0):
    """Gaze shifts every `every` frames (3 s): `before` of them in the second phase, then `shifts` in the third; at
    each the eyes jump `jump` deg off centre (alternately left and right) the frame after onset, and (centring) come
    back exponentially as the neck takes over, slowly (pd_tau, s) while the neck's map has fewer than 20 samples,
    fast (map_tau) once it fires. Without centring the eyes stay off centre."""
    n = every * (before + shifts) + 10
    t = np.arange(n) * DT
    onset, phase, samples, eyes = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
    phase[every * before:] = 1.0
    for k in range(before + shifts):
        i = every * k
        onset[i] = 1.0
        done = max(0, k - before)  # phase-3 shifts so far: one neck-map sample each
        samples[i:] = done
        tau = pd_tau if done < 20 else map_tau
        after = np.arange(n - i - 1) * DT  # to the end: the next shift overwrites it
        eyes[i + 1:] = (-1) ** k * jump * (np.exp(-after / tau) if centring else 1.0)
    return {"t": t, "left_eye_pan_pos": eyes + 0.5, "right_eye_pan_pos": eyes - 0.5, "neck_pan_pos": -eyes,
            "neck_onset": onset, "neck_phase": phase, "neck_map_samples": samples}


class LearningMetrics(unittest.TestCase):
    """The Babybot's learning figures from synthetic logs (no binary): saccades_learned.trend and .eyes,
    learning.eyes, gaze_error, neck_learned and the development picture."""

    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="gazelab-learning-")
        self.addCleanup(shutil.rmtree, self.tmp, ignore_errors=True)

    def metrics(self, name, columns):
        import report  # noqa: E402 (scripts/report, on the path above)
        folder = os.path.join(self.tmp, name)
        write_run(folder, columns, BABYBOT, BABYBOT_SCENARIO)
        run = report.Run(folder)
        return run, report.compute_metrics(run)

    def test_the_landing_trend_compares_the_first_100_trials_with_the_last_100(self):
        # The left eye learns: 250 trials landing 8 deg off for the first 100, 2 deg for the last 100. The right
        # eye's twin does not: a constant 5 deg gives a ratio of 1.
        left = [8.0] * 100 + [4.0] * 50 + [2.0] * 100
        _, m = self.metrics("trend", saccade_log(left, [5.0] * 250))
        f = 128 / math.tan(math.radians(30.0))  # 256 px high, fovy 60 deg
        trend = m["saccades_learned"]["trend"]
        self.assertEqual((trend["first"]["trials"], trend["last"]["trials"]), (100, 100))
        self.assertAlmostEqual(trend["first"]["landing_error_deg"]["median"], 8.0, places=5)
        self.assertAlmostEqual(trend["last"]["landing_error_deg"]["median"], 2.0, places=5)
        self.assertAlmostEqual(trend["first"]["landing_error_px"]["median"], f * math.tan(math.radians(8.0)), places=3)
        self.assertAlmostEqual(trend["last"]["landing_error_px"]["median"], f * math.tan(math.radians(2.0)), places=3)
        self.assertAlmostEqual(trend["ratio"], 0.25, places=5)
        eyes = m["saccades_learned"]["eyes"]
        self.assertEqual(sorted(eyes), ["left", "right"])
        self.assertEqual(eyes["left"]["trend"], trend)  # the dominant eye under its own prefix too
        self.assertEqual(eyes["left"]["before"], m["saccades_learned"]["before"])
        self.assertEqual((eyes["right"]["before"]["trials"], eyes["right"]["after"]["trials"]), (40, 210))
        self.assertAlmostEqual(eyes["right"]["trend"]["ratio"], 1.0, places=6)
        self.assertEqual(sorted(m["learning"]["eyes"]), ["left", "right"])
        self.assertEqual(m["learning"]["eyes"]["left"]["jacobian_error_at_steps"],
                         m["learning"]["jacobian_error_at_steps"])
        # The right eye 0.5 deg off on every frame but its trials' onsets and landings (2 in 10), from
        # controller_start + 1 s on; a NaN frame is left out of the median and counts as outside.
        self.assertAlmostEqual(m["gaze_error"]["right"]["median_deg"], 0.5, places=5)
        self.assertAlmostEqual(m["gaze_error"]["right"]["within_2deg"], 0.8, delta=0.005)
        import learning  # noqa: E402
        self.assertEqual(learning.gaze_error(np.arange(5.0), np.array([9.0, math.nan, 1.0, 3.0, 1.0]), 1.0),
                         {"median_deg": 1.0, "within_2deg": 0.5})
        self.assertNotIn("neck_learned", m)  # no neck onsets in this log

    def test_the_landing_trend_of_few_trials_or_none(self):
        import learning  # noqa: E402
        # Under 100 trials first and last are the same trials: no trend, whatever the landings.
        few = learning.landing_trend([{"landing_deg": x} for x in np.linspace(10.0, 1.0, 30)], 100.0)
        self.assertEqual((few["first"]["trials"], few["last"]["trials"]), (30, 30))
        self.assertAlmostEqual(few["ratio"], 1.0)
        self.assertEqual(learning.landing_trend([], 100.0), {"first": {"trials": 0}, "last": {"trials": 0},
                                                             "ratio": None})

    def test_neck_learned_times_the_eyes_return_to_centre_before_and_after_the_necks_map(self):
        _, m = self.metrics("neck", neck_log(centring=True))
        neck = m["neck_learned"]
        self.assertAlmostEqual(neck["phase_from_s"], 2 * 75 * DT, places=5)
        # The two shifts before the third phase are left out; 20 under the PD, 20 once the neck's map fires.
        self.assertEqual((neck["pd"]["shifts"], neck["pd"]["centred"]), (20, 20))
        self.assertEqual((neck["map"]["shifts"], neck["map"]["centred"]), (20, 20))
        # 10 exp(-t / tau) falls within 2 deg after tau ln 5, on the next frame, one frame after the onset.
        for group, tau in (("pd", 1.0), ("map", 0.2)):
            want = (math.ceil(tau * math.log(5) / DT - 1e-9) + 1) * DT
            self.assertAlmostEqual(neck[group]["centring_time_s"]["median"], want, places=5, msg=group)
        self.assertLess(neck["map"]["centring_time_s"]["median"], neck["pd"]["centring_time_s"]["median"])

    def test_neck_learned_of_a_neck_that_never_takes_over_or_eyes_that_never_move(self):
        # The twins: eyes that stay off centre move but never centre; eyes that move 2 deg make no shift at all.
        _, m = self.metrics("stuck", neck_log(centring=False))
        for group in ("pd", "map"):
            self.assertEqual(m["neck_learned"][group],
                             {"shifts": 20, "centred": 0, "centring_time_s": {"median": None}})
        _, m = self.metrics("still", neck_log(centring=True, jump=2.0))
        for group in ("pd", "map"):
            self.assertEqual(m["neck_learned"][group]["shifts"], 0)

    def test_the_development_picture_has_the_necks_panel_only_where_the_neck_learned(self):
        import report  # noqa: E402
        drawn = []
        saved = report._save
        report._save = lambda fig, path: drawn.append((len(fig.axes), report.empty_panels(fig))) or plt.close(fig)
        try:
            saccades = saccade_log([8.0] * 100 + [2.0] * 100, [5.0] * 200, every=30)
            neck = neck_log(centring=True, shifts=78)
            n = min(len(saccades["t"]), len(neck["t"]))
            with_neck = {k: v[:n] for k, v in {**saccades, **neck}.items()}
            run, _ = self.metrics("with_neck", with_neck)
            report.plot_development(run, "development.png")
            run, _ = self.metrics("without_neck", saccades)
            report.plot_development(run, "development.png")
        finally:
            report._save = saved
        # C, the landing errors and the centring times; the twin without neck onsets has no third panel. Neither
        # has an empty panel.
        self.assertEqual(drawn, [(3, []), (2, [])])


if __name__ == "__main__":
    unittest.main()
