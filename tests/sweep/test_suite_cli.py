"""`gazelab test`: a scenario suite's verdicts, its JUnit XML (read back with a strict XML parser), the run folders it
keeps, and its exit codes: 0 when every expectation holds, 1 when one fails, 2 on bad input."""

import os
import shutil
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

BINARY = os.environ["GAZELAB_BINARY"]
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "sweep")


def gazelab(*args, cwd=None):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, cwd=cwd)


class Suite(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="gazelab-suite-")
        self.scenarios = os.path.join(self.tmp, "scenarios")
        os.makedirs(self.scenarios)
        with open(os.path.join(DATA, "base.yaml")) as f:
            rig = os.path.abspath(os.path.join(DATA, "../../../rigs/sim.yaml"))
            self.base = f.read().replace("../../../rigs/sim.yaml", rig)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def write(self, name, text):
        with open(os.path.join(self.scenarios, name), "w") as f:
            f.write(text)

    def run_suite(self):
        junit = os.path.join(self.tmp, "junit.xml")
        out = os.path.join(self.tmp, "runs")
        p = gazelab("test", self.scenarios, "--junit", junit, "--out", out, "-j", "2")
        return p, junit, out

    def test_expectations_that_hold_pass_with_valid_junit(self):
        self.write("noisy.yaml", self.base)
        p, junit, out = self.run_suite()
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        self.assertRegex(p.stdout, r"noisy\s+tracking.mean\s+between 1.4 and 2.4\s+[0-9.]+\s+pass")
        suite = ET.parse(junit).getroot()
        self.assertEqual(suite.tag, "testsuites")
        case = suite.find("testsuite/testcase")
        self.assertEqual(case.get("name"), "noisy")
        self.assertIsNone(case.find("failure"))
        self.assertEqual(suite.get("failures"), "0")
        self.assertFalse(os.path.exists(os.path.join(out, "noisy")), "a passing run folder is not kept")

    def test_twin_a_broken_expectation_fails_naming_figure_and_bound(self):
        self.write("noisy.yaml", self.base)
        # The same run with twice the noise: the mean error (3.8 px) breaks the bound set for 1.5 px.
        self.write("broken.yaml", self.base.replace("noise_px: 1.5", "noise_px: 3.0"))
        p, junit, out = self.run_suite()
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        self.assertRegex(p.stdout, r"broken\s+tracking.mean\s+between 1.4 and 2.4\s+[0-9.]+\s+FAIL")
        cases = {c.get("name"): c for c in ET.parse(junit).getroot().iter("testcase")}
        self.assertIsNone(cases["noisy"].find("failure"))
        failure = cases["broken"].find("failure")
        self.assertIsNotNone(failure)
        self.assertIn("tracking.mean", failure.get("message"))
        self.assertIn("expected between 1.4 and 2.4", failure.get("message"))
        self.assertEqual(ET.parse(junit).getroot().get("failures"), "1")
        self.assertTrue(os.path.isfile(os.path.join(out, "broken", "metrics.json")), "a failure's run folder is kept")
        self.assertFalse(os.path.exists(os.path.join(out, "noisy")))

    def test_a_run_that_fails_is_an_error_in_junit(self):
        # The report cannot run (its Python is /bin/false): the run exits 1 with no metrics to judge.
        self.write("noisy.yaml", self.base)
        junit = os.path.join(self.tmp, "junit.xml")
        p = subprocess.run([BINARY, "test", self.scenarios, "--junit", junit, "--out", os.path.join(self.tmp, "r")],
                           capture_output=True, text=True, env={**os.environ, "GAZELAB_PYTHON": "/bin/false"})
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        self.assertRegex(p.stdout, r"noisy\s+\(run\)\s+exit 0\s+exit 1\s+ERROR")
        error = ET.parse(junit).getroot().find("testsuite/testcase/error")
        self.assertIsNotNone(error)
        self.assertIn("report failed", error.get("message"))

    def test_a_run_past_its_timeout_is_stopped_and_an_error(self):
        # 600 s simulated cannot finish within 20 s of wall clock here: with its video on, both eyes are rendered
        # and it runs at about 10x real time (without, the truth tracker needs no render and it runs at 200x); the
        # same scenario at 1.5 s does, even on a loaded machine (the twin).
        self.write("long.yaml", self.base.replace("duration: 1.5", "duration: 600").replace("video: false", "video: true"))
        self.write("short.yaml", self.base)
        junit = os.path.join(self.tmp, "junit.xml")
        p = gazelab("test", self.scenarios, "--timeout", "20", "--junit", junit, "--out", os.path.join(self.tmp, "r"),
                    "-j", "2")
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)
        cases = {c.get("name"): c for c in ET.parse(junit).getroot().iter("testcase")}
        self.assertIn("longer than --timeout 20 s", cases["long"].find("error").get("message"))
        self.assertIsNone(cases["short"].find("error"))
        self.assertIsNone(cases["short"].find("failure"))

    def test_bad_input_exits_2_naming_file_line_and_key_before_anything_runs(self):
        self.write("good.yaml", self.base)
        self.write("bad.yaml", self.base + "  - tracking.precison_5px >= 0.9\n")
        p, junit, out = self.run_suite()
        self.assertEqual(p.returncode, 2, p.stdout + p.stderr)
        bad = os.path.join(self.scenarios, "bad.yaml")
        self.assertIn(f"{bad}:18: expect[2]: no metric provides 'tracking.precison_5px'", p.stderr)
        self.assertFalse(os.path.exists(out), "nothing ran")
        self.assertFalse(os.path.exists(junit))

    def test_a_folder_without_scenarios_is_bad_input(self):
        empty = os.path.join(self.tmp, "empty")
        os.makedirs(empty)
        p = gazelab("test", empty)
        self.assertEqual(p.returncode, 2)
        self.assertIn(f"{empty}: no scenario (*.yaml) in this folder", p.stderr)


if __name__ == "__main__":
    unittest.main()
