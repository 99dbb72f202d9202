"""`gazelab sweep --slurm` on a real one-node Slurm cluster (slurm_cluster.py, started under a temporary directory):
one job array of six tasks and a dependent aggregation job; its sweep.csv must equal the local executor's, byte for
byte. Needs root to start the cluster: without it the test fails and says why."""

import json
import os
import subprocess
import tempfile
import unittest

from slurm_cluster import SlurmCluster

BINARY = os.environ["GAZELAB_BINARY"]
DATA = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "sweep"))
SIX = os.path.join(DATA, "six.yaml")


def csv_bytes(out):
    with open(os.path.join(out, "sweep.csv"), "rb") as f:
        return f.read()


class SlurmSweep(unittest.TestCase):
    def test_job_array_gives_the_local_sweep_csv(self):
        with tempfile.TemporaryDirectory(prefix="gazelab-slurm-") as tmp:
            with SlurmCluster(tmp) as cluster:
                out = os.path.join(tmp, "on_slurm")
                p = subprocess.run([BINARY, "sweep", SIX, "--out", out, "--slurm", "--partition", "test",
                                    "--time", "00:10:00"], capture_output=True, text=True, env=cluster.env)
                self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
                self.assertIn("submitted job array", p.stdout)
                with open(os.path.join(out, "slurm", "jobs.json")) as f:
                    jobs = json.load(f)
                self.assertEqual(jobs["points"], list(range(6)))
                self.assertFalse(os.path.exists(os.path.join(out, "sweep.csv")), "the aggregation waits for the array")
                cluster.wait_idle(400)
                self.assertEqual(len(jobs["arrays"]), 1)
                array = jobs["arrays"][0]
                self.assertEqual(cluster.job_state(array), "COMPLETED")
                self.assertEqual(cluster.job_state(jobs["collect"]), "COMPLETED")
                for i in range(6):
                    self.assertTrue(os.path.isfile(os.path.join(out, "slurm", f"{array}_{i}.out")))
            local = os.path.join(tmp, "local")
            p = subprocess.run([BINARY, "sweep", SIX, "--out", local, "-j", "2"], capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            self.assertEqual(csv_bytes(out), csv_bytes(local))
            self.assertEqual(len(csv_bytes(out).splitlines()), 7)

            # Twin: the same sweep with other seeds is another table, so the equality above says something.
            other = os.path.join(tmp, "other.yaml")
            with open(SIX) as f:
                text = f.read()
            with open(other, "w") as f:
                f.write(text.replace("seeds: [1, 2]", "seeds: [4, 5]").replace("base.yaml", f"{DATA}/base.yaml"))
            p = subprocess.run([BINARY, "sweep", other, "--out", os.path.join(tmp, "other"), "-j", "2"],
                               capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            self.assertNotEqual(csv_bytes(os.path.join(tmp, "other")), csv_bytes(local))

    def test_resubmitting_a_complete_sweep_submits_nothing(self):
        with tempfile.TemporaryDirectory(prefix="gazelab-slurm-") as tmp:
            out = os.path.join(tmp, "done")
            p = subprocess.run([BINARY, "sweep", SIX, "--out", out, "-j", "2"], capture_output=True, text=True)
            self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
            with SlurmCluster(tmp) as cluster:
                p = subprocess.run([BINARY, "sweep", SIX, "--out", out, "--slurm"], capture_output=True, text=True,
                                   env=cluster.env)
                self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
                self.assertIn("6 of 6 points already complete", p.stdout)
                self.assertNotIn("submitted", p.stdout)
                self.assertEqual(cluster.squeue().strip(), "")


if __name__ == "__main__":
    unittest.main()
