#!/usr/bin/python3
"""Soak benchmark: one long simulated run (default: uc9_face for an hour, no video, no frame archive, no report) with
the process's resident memory sampled at every simulated minute. Memory may grow while the first minute warms up
(MuJoCo, the renderer, DI's maps); after it, growth must stay under --limit (5%). Prints one row per minute and
the verdict; exits 1 when the growth is over the limit or the run fails.

    tests/bench/soak.py [--gazelab build/gazelab] [--scenario scenarios/uc9_face.yaml] [--minutes 60] [--limit 5]

The simulated time is read from the run's log.csv as it grows (RUN.partial/log.csv); the memory is VmRSS of
/proc/PID/status, polled every half second of wall clock and taken at the first poll past each simulated minute.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def rss_mb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def sim_time(log):
    """The t of the last complete row of the growing log.csv (0 before the first)."""
    try:
        with open(log, "rb") as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 4096))
            lines = f.read().split(b"\n")
    except FileNotFoundError:
        return 0.0
    for line in reversed(lines[:-1]):  # the last piece may be a row still being written
        try:
            return float(line.split(b",", 1)[0])
        except ValueError:
            continue
    return 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gazelab", default=os.path.join(ROOT, "build", "gazelab"))
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "uc9_face.yaml"))
    ap.add_argument("--minutes", type=int, default=60)
    ap.add_argument("--limit", type=float, default=5.0, help="allowed growth after the first minute, percent")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="gazelab-soak-") as tmp:
        out = os.path.join(tmp, "run")
        argv = [args.gazelab, "run", args.scenario, "--out", out, "--no-report", "--set", f"duration={60 * args.minutes}",
                "--set", "record.video=false", "--set", "record.frames=false"]
        t0 = time.monotonic()
        # The run's progress goes to a file: a pipe no one reads until the end fills up and stops the run.
        err_file = open(os.path.join(tmp, "run.log"), "w+")
        p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=err_file, text=True)
        samples, minute = [], 1
        while p.poll() is None:
            t = sim_time(os.path.join(out + ".partial", "log.csv"))
            if t >= 60 * minute:
                try:
                    samples.append((minute, t, rss_mb(p.pid), time.monotonic() - t0))
                except FileNotFoundError:
                    break
                m, ts, mb, wall = samples[-1]
                print(f"minute {m:3d}  t = {ts:7.1f} s  RSS {mb:7.1f} MB  ({wall:6.0f} s wall)", flush=True)
                minute += 1
            time.sleep(0.5)
        p.wait()
        err_file.seek(0)
        err = err_file.read().strip().splitlines()
        err_file.close()
        if p.returncode != 0:
            sys.exit(f"the run failed ({p.returncode}): {err[-1] if err else ''}")
    if len(samples) < 2:
        sys.exit("the run was too short to sample two minutes")
    first = samples[0][2]
    peak = max(s[2] for s in samples[1:])
    growth = 100.0 * (peak - first) / first
    wall = samples[-1][3]
    print(f"{args.minutes} min simulated in {wall:.0f} s: RSS {first:.1f} MB after the first minute, at most "
          f"{peak:.1f} MB after it: growth {growth:+.2f}% (limit {args.limit}%)")
    sys.exit(0 if growth < args.limit else 1)


if __name__ == "__main__":
    main()
