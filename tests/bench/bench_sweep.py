#!/usr/bin/python3
"""Benchmark: the same 6-point sweep (sweep_bench.yaml) with -j 2 against -j 1, in one run, best of --repeat,
each into a fresh folder. Prints the wall times and the speed-up (aim: >= 1.6x on a 2-core machine).

    tests/bench/bench_sweep.py [--gazelab build/gazelab] [--repeat 2] [--jobs 2]
"""

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def timed(gazelab, jobs, tmp, k):
    out = os.path.join(tmp, f"j{jobs}_{k}")
    t0 = time.monotonic()
    p = subprocess.run([gazelab, "sweep", os.path.join(HERE, "sweep_bench.yaml"), "--out", out, "-j", str(jobs)],
                       capture_output=True, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        sys.exit(f"the sweep failed with -j {jobs}: {p.stderr.strip()}")
    shutil.rmtree(out)
    return wall


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gazelab", default=os.path.join(ROOT, "build", "gazelab"))
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="gazelab-bench-sweep-") as tmp:
        serial, parallel = [], []
        for k in range(args.repeat):  # interleaved, so that a busy moment costs both alike
            serial.append(timed(args.gazelab, 1, tmp, k))
            parallel.append(timed(args.gazelab, args.jobs, tmp, k))
    one, many = min(serial), min(parallel)
    print(f"6-point sweep on {os.cpu_count()} cores: -j 1 {one:.1f} s, -j {args.jobs} {many:.1f} s "
          f"(best of {args.repeat}): {one / many:.2f}x")


if __name__ == "__main__":
    main()
