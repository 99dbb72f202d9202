"""report.html from real uc9_step and uc9_pendulum runs: every picture it references exists and is a valid PNG,
and its metrics table shows the numbers of metrics.json. Needs GAZELAB_BINARY (set by ctest)."""

import html.parser
import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
BINARY = os.environ.get("GAZELAB_BINARY", os.path.join(ROOT, "build", "gazelab"))
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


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
            subprocess.run([BINARY, "run", os.path.join(ROOT, "scenarios", name + ".yaml"), "--out", out,
                            "--set", "record.frames=false"], check=True, capture_output=True)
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
                page = self.check_page(folder, ["deviations.png", "reliabilities.png", "saliency.png",
                                                "truth_estimate.png", "main_sequence.png"])
                self.assertIn("video.avi", [os.path.basename(h) for h in page.links if h])
                metrics = json.load(open(os.path.join(folder, "metrics.json")))
                self.assertIn("step_response", metrics)
                self.assertIn("tracking", metrics)
                if name == "uc9_pendulum":
                    self.assertIn("oscillation", metrics)
                    self.assertGreater(metrics["oscillation"]["gain"], 0.3)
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
                # The step settles: the report's numbers are the controller's, not placeholders.
                step = metrics["step_response"]["visual_error_px"]
                if name == "uc9_step":
                    self.assertLess(step["settling_time"], 1.5)
                    self.assertLess(step["overshoot_pct"], 5.0 / 75.0 * 100)

    def test_two_runs_overlay_into_one_page(self):
        out = os.path.join(self.tmp, "compare")
        subprocess.run([BINARY, "report", self.runs["uc9_step"], self.runs["uc9_pendulum"], "--out", out],
                       check=True, capture_output=True)
        page = self.check_page(out, ["deviations.png", "reliabilities.png", "truth_estimate.png",
                                     "main_sequence.png"])
        metrics = json.load(open(os.path.join(out, "metrics.json")))
        self.assertEqual(len(metrics), 2)
        self.assertEqual(len(page.cells["tracking.mean"]), 2)  # one column per run

    def test_report_of_a_folder_that_is_no_run_fails_clearly(self):
        p = subprocess.run([BINARY, "report", self.tmp], capture_output=True, text=True)
        self.assertEqual(p.returncode, 2)
        self.assertIn("not a run folder", p.stderr)


if __name__ == "__main__":
    unittest.main()
