"""`gazelab test scenarios/ -j 2 --junit FILE`, as the README and the example CI workflow run it: every shipped
scenario's expect: list holds on main, and the JUnit XML parses with a strict XML parser, a testcase per scenario
and no failure. The longest test of the suite: about 13 minutes on these 2-core machines (the PTZ person and zoom
runs, 30-40 s simulated on two 640x480 cameras, take 5-7 minutes each)."""

import glob
import os
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

BINARY = os.environ["GAZELAB_BINARY"]
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


class ShippedSuite(unittest.TestCase):
    def test_every_expectation_holds_and_junit_is_valid(self):
        files = sorted(glob.glob(os.path.join(ROOT, "scenarios", "*.yaml")))
        with tempfile.TemporaryDirectory(prefix="gazelab-shipped-") as tmp:
            junit = os.path.join(tmp, "junit.xml")
            p = subprocess.run([BINARY, "test", os.path.join(ROOT, "scenarios"), "-j", "2", "--junit", junit, "--out",
                                os.path.join(tmp, "runs")], capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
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


if __name__ == "__main__":
    unittest.main()
