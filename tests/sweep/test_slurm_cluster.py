"""tests/sweep/slurm_cluster.py against the real thing: a one-node Slurm cluster under a temporary directory runs a
4-task array and the jobs that depend on it, and leaves no daemon behind. Needs root and Debian's slurm-wlm and
munge (scripts/setup.sh); without them these tests fail, saying why, rather than skip."""

import os
import socket
import tempfile
import time
import unittest

import slurm_cluster
from slurm_cluster import SlurmCluster, _alive

ARRAY = "0-3"
TASKS = range(4)


class ClusterTestCase(unittest.TestCase):
    def start(self, tmp):
        """Enters a SlurmCluster under tmp; a failure to start fails the test with the cluster's message."""
        cluster = SlurmCluster(tmp)
        try:
            cluster.__enter__()
            return cluster
        except RuntimeError as e:
            why = str(e)
        self.fail(why)

    def stop_and_check_gone(self, cluster):
        pids = dict(cluster.daemon_pids)
        self.assertEqual(sorted(pids), ["munged", "slurmctld", "slurmd"])
        cluster.__exit__(None, None, None)
        alive = {name: pid for name, pid in pids.items() if _alive(pid)}
        self.assertEqual(alive, {}, "daemons left running after the cluster's __exit__")
        self.assertEqual(cluster._leftover_pids(set()), set(), "job processes left after the cluster's __exit__")

    def submit_array(self, cluster, out):
        return cluster.sbatch([f"--array={ARRAY}", f"--output={out}/%A_%a.txt", "--wrap",
                               "echo task $SLURM_ARRAY_TASK_ID"])

    def check_array(self, cluster, out, array):
        self.assertEqual(cluster.job_state(array), "COMPLETED")
        for i in TASKS:
            with self.subTest(task=i):
                with open(os.path.join(out, f"{array}_{i}.txt")) as f:
                    self.assertEqual(f.read().strip(), f"task {i}")
        return max(os.stat(os.path.join(out, f"{array}_{i}.txt")).st_mtime_ns for i in TASKS)


class ArrayAndDependencies(ClusterTestCase):
    def test_afterok_job_runs_after_every_task(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            os.mkdir(out)
            t0 = time.monotonic()
            cluster = self.start(tmp)
            try:
                t_up = time.monotonic()
                array = self.submit_array(cluster, out)
                after = cluster.sbatch([f"--dependency=afterok:{array}", f"--output={out}/after_%j.log", "--wrap",
                                        f"echo dependent > {out}/after.txt"])
                cluster.wait_idle(120)
                t_done = time.monotonic()
                last_task = self.check_array(cluster, out, array)
                self.assertEqual(cluster.job_state(after), "COMPLETED")
                marker = os.path.join(out, "after.txt")
                self.assertTrue(os.path.exists(marker), "the afterok job did not write its file")
                with open(marker) as f:
                    self.assertEqual(f.read().strip(), "dependent")
                self.assertGreaterEqual(os.stat(marker).st_mtime_ns, last_task,
                                        "the afterok job's file is older than a task's output")
            finally:
                self.stop_and_check_gone(cluster)
            t_end = time.monotonic()
            print(f"\n  start {t_up - t0:.2f} s, array + afterok job {t_done - t_up:.2f} s, "
                  f"stop {t_end - t_done:.2f} s, total {t_end - t0:.2f} s", flush=True)

    def test_afternotok_job_never_runs_when_the_array_succeeds(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            os.mkdir(out)
            cluster = self.start(tmp)
            try:
                array = self.submit_array(cluster, out)
                notok = cluster.sbatch([f"--dependency=afternotok:{array}", "--kill-on-invalid-dep=yes",
                                        f"--output={out}/notok_%j.log", "--wrap", f"echo ran > {out}/notok.txt"])
                cluster.wait_idle(120)
                self.check_array(cluster, out, array)
                self.assertEqual(cluster.job_state(notok), "CANCELLED")
                self.assertFalse(os.path.exists(os.path.join(out, "notok.txt")), "the afternotok job ran")
                self.assertFalse(os.path.exists(os.path.join(out, f"notok_{notok}.log")), "the afternotok job ran")
            finally:
                self.stop_and_check_gone(cluster)


class FailedStart(ClusterTestCase):
    def test_slurmctld_that_cannot_bind_raises_with_its_log_and_leaves_nothing(self):
        held = socket.socket(socket.AF_INET, socket.SOCK_STREAM)  # bound, not listening: connections are refused
        held.bind(("", 0))
        port = held.getsockname()[1]
        real_free_ports = slurm_cluster._free_ports
        slurm_cluster._free_ports = lambda n: [port] + real_free_ports(n - 1)
        try:
            with tempfile.TemporaryDirectory() as tmp:
                cluster = SlurmCluster(tmp)
                with self.assertRaises(RuntimeError) as caught:
                    with cluster:
                        self.fail("the cluster started on a port already taken")
                message = str(caught.exception)
                if "needs root" in message or "not found" in message:
                    self.fail(message)
                self.assertIn("slurmctld exited", message)
                self.assertIn("Address already in use", message)
                self.assertIn("slurmctld.log", message)
                munged = cluster.daemon_pids.get("munged")
                self.assertIsNotNone(munged, "munged should have started before slurmctld failed")
                self.assertFalse(_alive(munged), "munged left running after a failed start")
                self.assertEqual(cluster._leftover_pids(set()), set())
        finally:
            slurm_cluster._free_ports = real_free_ports
            held.close()


if __name__ == "__main__":
    unittest.main()
