#!/usr/bin/python3
"""Every shipped scenario's log.csv, byte for byte, from two builds: what a change to the loop must leave alone.

  tests/tools/same_logs.py record DIR [--binary BUILD/gazelab] [--seconds 4]
  tests/tools/same_logs.py compare DIR_BEFORE DIR_AFTER

`record` runs each scenario in scenarios/ for its first SECONDS (simulated; video and report off), and the
hardware-in-the-loop variants through the emulated rigs, two at a time, and keeps each log.csv as DIR/<name>.csv.
`compare` names every log that differs, and the first line where it does; it exits 1 if any does. Record with the
build before a change, again with the build after, then compare.
"""

import argparse
import concurrent.futures
import filecmp
import glob
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# Hardware in the loop: (name, scenario, rig, extra settings) - every command crosses an emulated line.
EMULATED = [
    ("uc9_pendulum@uc9_emulated", "uc9_pendulum", "uc9_emulated", []),
    ("uc9_pendulum@uc9_maestro_emulated", "uc9_pendulum", "uc9_maestro_emulated", []),
    ("babybot_track@babybot_emulated", "babybot_track", "babybot_emulated", []),
    ("ptz_step@ptz_emulated", "ptz_step", "ptz_emulated", ["actuator_override={axes: [pan, tilt], model: visca}"]),
]


def runs(seconds):
    for f in sorted(glob.glob(os.path.join(ROOT, "scenarios", "*.yaml"))):
        name = os.path.splitext(os.path.basename(f))[0]
        yield name, f, None, []
    for name, scenario, rig, sets in EMULATED:
        yield name, os.path.join(ROOT, "scenarios", scenario + ".yaml"), os.path.join(ROOT, "rigs", rig + ".yaml"), sets


def record_one(binary, seconds, out, tmp, name, scenario, rig, sets):
    folder = os.path.join(tmp, name)
    args = [binary, "run", scenario, "--no-report", "--out", folder, "--set", f"duration={seconds}",
            "--set", "record.video=false"]
    for s in sets:
        args += ["--set", s]
    if rig:
        args += ["--rig", rig]
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != 0:
        return f"{name}: gazelab run failed ({p.returncode}): {p.stderr.strip()[-400:]}"
    shutil.copyfile(os.path.join(folder, "log.csv"), os.path.join(out, name + ".csv"))
    shutil.rmtree(folder)
    return None


def record(args):
    os.makedirs(args.dir, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="gazelab-same-logs-") as tmp, \
            concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        jobs = [pool.submit(record_one, args.binary, args.seconds, args.dir, tmp, *r) for r in runs(args.seconds)]
        errors = [e for e in (j.result() for j in jobs) if e]
    for e in errors:
        print(e, file=sys.stderr)
    print(f"{len(jobs) - len(errors)} logs in {args.dir}")
    return 1 if errors else 0


def first_difference(a, b):
    with open(a) as fa, open(b) as fb:
        la, lb = fa.readlines(), fb.readlines()
    for i, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return f"line {i + 1}:\n  before {x.rstrip()[:300]}\n  after  {y.rstrip()[:300]}"
    return f"{len(la)} lines before, {len(lb)} after"


def compare(args):
    before = sorted(os.listdir(args.before))
    after = set(os.listdir(args.after))
    differ = 0
    for name in before:
        if name not in after:
            print(f"{name}: missing after")
            differ += 1
        elif not filecmp.cmp(os.path.join(args.before, name), os.path.join(args.after, name), shallow=False):
            print(f"{name}: differs at {first_difference(os.path.join(args.before, name), os.path.join(args.after, name))}")
            differ += 1
    for name in sorted(after - set(before)):
        print(f"{name}: new after")
        differ += 1
    print(f"{len(before) - differ} of {len(before)} logs byte-identical")
    return 1 if differ else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("record")
    r.add_argument("dir")
    r.add_argument("--binary", default=os.path.join(ROOT, "build", "gazelab"))
    r.add_argument("--seconds", type=float, default=4.0)
    r.add_argument("--jobs", type=int, default=2)
    c = sub.add_parser("compare")
    c.add_argument("before")
    c.add_argument("after")
    args = parser.parse_args()
    return record(args) if args.command == "record" else compare(args)


if __name__ == "__main__":
    sys.exit(main())
