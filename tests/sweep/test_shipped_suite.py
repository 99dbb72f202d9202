"""`gazelab test` on the shipped scenarios: every expect: list holds on main, and the JUnit XML it writes parses
with a strict XML parser, a testcase per scenario and no failure.

Four scenarios are left to tests/scenario/test_ptz.cpp, which runs them with their own assertions: the person
and zoom runs of the PTZ rig are 30-40 s simulated at 640x480 on two cameras, about 0.25x real time here, so 7 or
more minutes each on these 2-core machines (the whole shipped suite takes 17 min with -j 2). Run them with
`gazelab test scenarios/`."""

import glob
import os
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

BINARY = os.environ["GAZELAB_BINARY"]
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SLOW = {"ptz_person_30", "ptz_person_50", "ptz_person_70", "ptz_zoom"}


class ShippedSuite(unittest.TestCase):
    def test_every_expectation_holds_and_junit_is_valid(self):
        files = sorted(glob.glob(os.path.join(ROOT, "scenarios", "*.yaml")))
        chosen = [f for f in files if os.path.splitext(os.path.basename(f))[0] not in SLOW]
        self.assertEqual(len(files) - len(chosen), len(SLOW), "every slow scenario is still shipped")
        with tempfile.TemporaryDirectory(prefix="gazelab-shipped-") as tmp:
            junit = os.path.join(tmp, "junit.xml")
            p = subprocess.run([BINARY, "test", *chosen, "-j", "2", "--junit", junit, "--out",
                                os.path.join(tmp, "runs")], capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            root = ET.parse(junit).getroot()
            cases = list(root.iter("testcase"))
            self.assertEqual(len(cases), len(chosen))
            self.assertEqual(root.get("failures"), "0")
            self.assertEqual(root.get("errors"), "0")
            for case in cases:
                with self.subTest(scenario=case.get("name")):
                    self.assertIsNone(case.find("failure"))
                    # Each shipped scenario says what it must show: at least two expectations, all evaluated.
                    out = case.find("system-out").text or ""
                    self.assertGreaterEqual(out.count("pass "), 2, out)
        # Every shipped scenario, the slow ones too, has expectations that check accepts.
        for f in files:
            with self.subTest(check=os.path.basename(f)):
                with open(f) as fh:
                    self.assertIn("\nexpect:\n", fh.read())
                self.assertEqual(subprocess.run([BINARY, "check", f], capture_output=True).returncode, 0)


if __name__ == "__main__":
    unittest.main()
