"""`gazelab test scenarios/ -j 2 --junit FILE`, as the README and the example CI workflow run it: every shipped
scenario's expect: list holds on main, and the JUnit XML parses with a strict XML parser, a testcase per scenario
and no failure; every JSON file of every run folder (summary, metrics, frame index, ...) parses with a strict
JSON parser. The longest test of the suite: 13.9 minutes in .ci/run on these 2-core machines, beside the other tests
(the PTZ person and zoom runs, 30-40 s simulated on two 640x480 cameras, take 5-7 CPU-minutes each)."""

import glob
import html
import json
import os
import re
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

import yaml

BINARY = os.environ["GAZELAB_BINARY"]
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def _refuse(word):
    raise ValueError(f"{word} is not JSON")


def strict_json(text):
    """json.loads as RFC 8259 reads: NaN, Infinity and -Infinity (which Python's json accepts) are refused."""
    return json.loads(text, parse_constant=_refuse)


# Run folders of the shipped suite whose learned.json is shipped as the Babybot's learned state.
LEARNED = {"babybot_development": "models/heads/babybot/learned_paper.json",
           "babybot_development_best": "models/heads/babybot/learned.json"}


class ShippedSuite(unittest.TestCase):
    def test_every_expectation_holds_and_junit_is_valid(self):
        files = sorted(glob.glob(os.path.join(ROOT, "scenarios", "*.yaml")))
        with tempfile.TemporaryDirectory(prefix="gazelab-shipped-") as tmp:
            junit = os.path.join(tmp, "junit.xml")
            runs = os.path.join(tmp, "runs")
            p = subprocess.run([BINARY, "test", os.path.join(ROOT, "scenarios"), "-j", "2", "--junit", junit, "--out",
                                runs, "--keep"], capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            folders = sorted(d for d in glob.glob(os.path.join(runs, "*")) if os.path.isdir(d))
            self.assertEqual(len(folders), len(files))
            for folder in folders:
                found = glob.glob(os.path.join(folder, "**", "*.json"), recursive=True)
                names = {os.path.relpath(f, folder) for f in found}
                self.assertTrue({"summary.json", "metrics.json", "head.json"} <= names, (folder, names))
                for f in found:
                    with self.subTest(json=os.path.relpath(f, runs)), open(f) as fh:
                        strict_json(fh.read())
            for folder in folders:
                with self.subTest(report=os.path.basename(folder)):
                    self.check_report_fits_the_run(folder)
            for name, shipped in LEARNED.items():
                with self.subTest(learned=shipped):
                    self.check_learned_is_the_runs(os.path.join(runs, name), os.path.join(ROOT, shipped))
            root = ET.parse(junit).getroot()
            cases = list(root.iter("testcase"))
            self.assertEqual(len(cases), len(files))
            self.assertEqual(root.get("failures"), "0")
            self.assertEqual(root.get("errors"), "0")
            for case in cases:
                with self.subTest(scenario=case.get("name")):
                    self.assertIsNone(case.find("failure"))
                    # Each shipped scenario says what it must show, and every expectation was evaluated.
                    out = case.find("system-out").text or ""
                    self.assertGreaterEqual(out.count("pass "), 1, out)
                    self.assertNotIn("FAIL ", out)
        for f in files:
            with self.subTest(expect=os.path.basename(f)):
                with open(f) as fh:
                    self.assertIn("\nexpect:\n", fh.read())

    def check_learned_is_the_runs(self, folder, shipped):
        """The Babybot's shipped learned state is what scripts/learn_babybot.sh makes: that run's learned.json, which
        the shipped suite's run of the same scenario writes again here: the same eyes and maps, the same counts of
        pairs learned, the same C to a part in a million."""
        with open(os.path.join(folder, "learned.json")) as f:
            made = json.load(f)
        with open(shipped) as f:
            kept = json.load(f)
        self.assertEqual(len(made["eyes"]), len(kept["eyes"]))
        for a, b in zip(made["eyes"], kept["eyes"]):
            self.assertEqual(a["jacobian"]["samples"], b["jacobian"]["samples"])
            self.assertEqual(a["map"]["samples"], b["map"]["samples"])
            for ra, rb in zip(a["jacobian"]["C"], b["jacobian"]["C"]):
                for x, y in zip(ra, rb):
                    self.assertAlmostEqual(x, y, delta=1e-6 * max(abs(y), 1e-3))
        self.assertEqual(made.get("neck_map", {}).get("samples"), kept.get("neck_map", {}).get("samples"))

    def check_report_fits_the_run(self, folder):
        """The whole report (pictures and page) of one shipped run: step figures only where the stimulus steps,
        oscillation figures only for a periodic stimulus, no saccades in uc9_pendulum's pursuit, no empty panel
        (report.py marks each picture's empty panels; test_report.py's twin shows the check finds one)."""
        p = subprocess.run([os.environ.get("GAZELAB_PYTHON", "/usr/bin/python3"),
                            os.path.join(ROOT, "scripts", "report", "report.py"), folder],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        with open(os.path.join(folder, "scenario.yaml")) as f:
            scenario = yaml.safe_load(f)
        with open(os.path.join(folder, "metrics.json")) as f:
            m = strict_json(f.read())
        stimulus = scenario.get("stimulus") or {}
        kind, motion = stimulus.get("type"), stimulus.get("motion")
        steps = kind == "step" or (kind == "person" and motion == "step")
        periodic = kind == "pendulum" or (kind == "person" and motion == "sine")
        if "step_response" in m:
            self.assertTrue(steps, f"step figures for a {kind} {motion or ''} stimulus")
        if "oscillation" in m:
            self.assertTrue(periodic, f"oscillation figures for a {kind} {motion or ''} stimulus")
        if scenario.get("name") == "uc9_pendulum":
            self.assertEqual(m["saccades"], [], "pursuit counted as saccades")
            self.assertIn("oscillation", m)
        with open(os.path.join(folder, "report.html")) as f:
            page = f.read()
        panels = re.findall(r"<figure data-empty-panels='([^']*)'>", page)
        self.assertEqual(len(panels), page.count("<img "))
        for empty in panels:
            self.assertEqual(json.loads(html.unescape(empty)), [])

    def test_the_strict_parser_refuses_what_python_writes_for_nan(self):
        # The twin: the check above fails on a figure written as NaN, as metrics.json was before it wrote null.
        for value in (float("nan"), float("inf"), -float("inf")):
            with self.subTest(value=value):
                with self.assertRaises(ValueError):
                    strict_json(json.dumps({"settling_time": value}))
        self.assertEqual(strict_json('{"settling_time": null}'), {"settling_time": None})


if __name__ == "__main__":
    unittest.main()
