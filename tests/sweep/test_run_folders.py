"""`gazelab run` with its default run folder: two runs of one scenario started together (the same second) leave two
complete folders, each its own log (its row count the frames its summary.json counts), and reports name the final
folder, not the `.partial` one they were built in."""

import csv
import json
import os
import subprocess
import tempfile
import unittest

BINARY = os.environ["GAZELAB_BINARY"]
BASE = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "sweep", "base.yaml"))


class DefaultRunFolders(unittest.TestCase):
    def test_two_runs_started_together_never_share_a_folder(self):
        with tempfile.TemporaryDirectory(prefix="gazelab-runs-") as tmp:
            procs = [subprocess.Popen([BINARY, "run", BASE], cwd=tmp, stdout=subprocess.PIPE,
                                      stderr=subprocess.PIPE, text=True) for _ in range(3)]
            outs = [p.communicate(timeout=300) for p in procs]
            for p, (out, err) in zip(procs, outs):
                self.assertEqual(p.returncode, 0, out + err)
            folders = sorted(os.listdir(os.path.join(tmp, "runs")))
            self.assertEqual(len(folders), 3, folders)
            self.assertFalse([f for f in folders if f.endswith(".partial")])
            named = sorted(os.path.basename(o.strip().split("run folder: ")[-1]) for o, _ in outs)
            self.assertEqual(named, folders, "each run reports its own folder")
            for f in folders:
                with self.subTest(folder=f):
                    run = os.path.join(tmp, "runs", f)
                    with open(os.path.join(run, "summary.json")) as fh:
                        frames = json.load(fh)["frames"]
                    with open(os.path.join(run, "log.csv"), newline="") as fh:
                        self.assertEqual(len(list(csv.reader(fh))) - 1, frames)
                    with open(os.path.join(run, "metrics.json")) as fh:
                        self.assertEqual(json.load(fh)["run"], f)
                    with open(os.path.join(run, "report.html")) as fh:
                        self.assertNotIn(".partial", fh.read())


if __name__ == "__main__":
    unittest.main()
