#!/usr/bin/python3
"""The Python session's overhead: the loop stepped from Python (Session.step with no action, every observation
built: images copied into numpy) against `gazelab run` on the same scenario, three runs each, on a quiet machine.

  PYTHONPATH=build/python /usr/bin/python3 tests/bench/bench_session.py [SCENARIO]

Prints each run's real-time factor over its loop (summary.json's loop_real_time_factor for the CLI; simulated
over wall seconds from the first step to the last for the session)."""

import json
import os
import subprocess
import sys
import tempfile
import time

import gazelab

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def main():
    scenario = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "scenarios", "uc9_pendulum_watch.yaml")
    binary = os.path.join(ROOT, "build", "gazelab")
    with tempfile.TemporaryDirectory(prefix="gazelab-bench-") as d:
        for i in range(3):
            out = os.path.join(d, f"cli{i}")
            subprocess.run([binary, "run", scenario, "--no-report", "--out", out], check=True, capture_output=True)
            with open(os.path.join(out, "summary.json")) as f:
                print(f"gazelab run     loop {json.load(f)['loop_real_time_factor']:.2f}x real time")
        for i in range(3):
            session = gazelab.Session(scenario, out=os.path.join(d, f"py{i}"))
            obs, _ = session.reset()
            start = time.perf_counter()
            truncated = False
            while not truncated:
                obs, _, _, truncated, _ = session.step()
            wall = time.perf_counter() - start
            session.close()
            print(f"Session.step    loop {obs['t'] / wall:.2f}x real time")


if __name__ == "__main__":
    main()
