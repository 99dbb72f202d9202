#!/usr/bin/python3
"""The PTZ rig's gain sweep: scenarios/ptz_step.yaml with the identified plant at P gains Kc across and beyond the
computed stability interval, at one or more dead times L. Each run gets a verdict (converges or not, from the
growth of the cameras' motion: report.py's stability block); the boundary between the two is then narrowed by
bisection on each side and set against the bounds the controller computed (continuous and sampled-data). Writes
sweep.csv, sweep.json and sweep.png (the final error against Kc, the bounds drawn) into --out.

    ptz_gain_sweep.py --out DIR [--latency 0.48 --latency 0.32] [--kc -1.0 ... 1.3] [-j 2] [--refine 3]

The loop is studied, not the vision: the truth tracker without the image's edge (beyond_image), 160x120 renders,
a far person and a small step (0.5 deg) so that the type-0 loop's large levels near the lower bound stay in front
of the cameras.
The grid alone (no bisection) is `sweeps/ptz_gain.yaml`, run by `gazelab sweep` (locally or on Slurm).

Needs Debian's python3-numpy, python3-matplotlib and python3-yaml: run it with /usr/bin/python3.
"""

import argparse
import concurrent.futures
import csv
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "report"))
import figures  # noqa: E402
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_KC = [-1.0, -0.8, -0.76, -0.7, -0.5, -0.2, 0.2, 0.5, 0.8, 0.95, 1.0, 1.05, 1.15, 1.3, 1.45, 1.6]
# The person 20 m away, the nose at the cameras' height midway between them (each camera turns 0.43 deg to it),
# stepping 0.5 deg: the type-0 loop's level near the lower bound (-34 times the target's angle at Kc = -0.71)
# stays in front of the cameras.
FAST = ["tracker={type: truth, every_camera: true, beyond_image: true}", "cameras.width=160",
        "cameras.height=120", "record.video=false", "stimulus.from=[0.159, -0.003, 20.0]",
        "stimulus.to=[-0.016, -0.003, 20.0]"]


def run_point(args, latency, kc):
    out = os.path.join(args.out, "runs", f"L{latency:.3f}_kc{kc:+.4f}")
    metrics = os.path.join(out, "metrics.json")
    if not os.path.exists(metrics):  # a finished point is not run again: an interrupted sweep resumes
        shutil.rmtree(out, ignore_errors=True)
        cmd = [args.gazelab, "run", args.scenario, "--out", out, "--set", f"controller.kc={kc}",
               "--set", f"latency={latency}", "--set", f"duration={args.duration}"]
        for s in FAST:
            cmd += ["--set", s]
        done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed: {done.stderr.strip()}")
    with open(metrics) as f:
        m = json.load(f)
    st = m["stability"]
    # The final error of the dominant pan against its reference (deg), from the log's last row.
    with open(os.path.join(out, "log.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    # The dominant camera is the first in the head's order of pan joints and reference columns.
    pan = next(k[:-4] for k in rows[0] if k.endswith("_pan_pos"))
    ref_col = next(k for k in rows[0] if k.endswith("_ref_pan_deg"))
    last = rows[-1]
    err = float(last[ref_col]) - float(last[f"{pan}_pos"])
    # metrics.json writes null for a bound that does not exist (no upper bound without a dead time): NaN here.
    st = {k: math.nan if v is None else v for k, v in st.items()}
    return {"latency": latency, "kc": kc, "converging": bool(st["converging"]),
            "growth_rate_per_s": st["growth_rate_per_s"], "final_error_deg": err, "lower": st["lower"],
            "upper": st["upper"], "lower_sampled": st["lower_sampled"], "upper_sampled": st["upper_sampled"]}


def boundary(points, side):
    """The (settling, not settling) pair of gains nearest each other on one side of zero."""
    pts = sorted((p for p in points if (p["kc"] > 0) == (side > 0)), key=lambda p: abs(p["kc"]))
    for a, b in zip(pts, pts[1:]):
        if a["converging"] and not b["converging"]:
            return a, b
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--latency", type=float, action="append", help="dead times L (s); default 0.48 and 0.32")
    ap.add_argument("--kc", type=float, nargs="+", default=DEFAULT_KC)
    ap.add_argument("--refine", type=int, default=3, help="bisection steps on each side's boundary")
    ap.add_argument("--duration", type=float, default=40.0)
    ap.add_argument("-j", type=int, default=2)
    ap.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "ptz_step.yaml"))
    ap.add_argument("--gazelab", default=os.path.join(ROOT, "build", "gazelab"))
    args = ap.parse_args()
    latencies = args.latency or [0.48, 0.32]
    os.makedirs(args.out, exist_ok=True)
    results, summary = [], []
    with concurrent.futures.ThreadPoolExecutor(args.j) as pool:
        for L in latencies:
            points = list(pool.map(lambda k: run_point(args, L, k), args.kc))
            for _ in range(args.refine):
                pairs = [p for p in (boundary(points, -1), boundary(points, +1)) if p]
                mids = [round(0.5 * (a["kc"] + b["kc"]), 5) for a, b in pairs]
                points += list(pool.map(lambda k: run_point(args, L, k), mids))
            results += points
            row = {"latency": L}
            for side, (continuous_key, sampled_key) in ((-1, ("lower", "lower_sampled")), (+1, ("upper", "upper_sampled"))):
                pair = boundary(points, side)
                name = "lower" if side < 0 else "upper"
                row[f"{name}_continuous"] = points[0][continuous_key]
                row[f"{name}_sampled"] = points[0][sampled_key]
                if pair:
                    found = 0.5 * (pair[0]["kc"] + pair[1]["kc"])
                    row[f"{name}_found"] = found
                    row[f"{name}_found_between"] = [pair[0]["kc"], pair[1]["kc"]]
                    row[f"{name}_off_sampled"] = abs(found - row[f"{name}_sampled"]) / abs(row[f"{name}_sampled"])
                else:
                    row[f"{name}_found"] = None
            summary.append(row)
            print(f"L = {L}: boundary found at {row['lower_found']} and {row['upper_found']}; sampled bounds "
                  f"{row['lower_sampled']:.4f} and {row['upper_sampled']:.4f}", file=sys.stderr)
    results.sort(key=lambda p: (p["latency"], p["kc"]))
    with open(os.path.join(args.out, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(results[0]))
        w.writeheader()
        w.writerows(results)
    with open(os.path.join(args.out, "sweep.json"), "w") as f:
        json.dump(figures.strict({"boundaries": summary, "points": results}), f, indent=2, allow_nan=False)
        f.write("\n")
    fig, axes = plt.subplots(len(latencies), 1, figsize=(8, 3.2 * len(latencies)), squeeze=False)
    for ax, L, row in zip(axes[:, 0], latencies, summary):
        pts = [p for p in results if p["latency"] == L]
        for ok, style in ((True, dict(color="tab:green", marker="o", label="converges")),
                          (False, dict(color="tab:red", marker="x", label="does not converge"))):
            sel = [p for p in pts if p["converging"] == ok]
            ax.scatter([p["kc"] for p in sel], [max(abs(p["final_error_deg"]), 1e-3) if not math.isnan(
                p["final_error_deg"]) else 1e3 for p in sel], **style)
        for key, ls, label in (("continuous", "--", "continuous-time bound"), ("sampled", "-", "sampled-data bound")):
            for i, side in enumerate(("lower", "upper")):
                if math.isnan(row[f"{side}_{key}"]):
                    continue  # no bound (without a dead time the interval is unbounded above)
                ax.axvline(row[f"{side}_{key}"], color="0.3", ls=ls, lw=1, label=label if i == 0 else None)
        ax.set_yscale("log")
        ax.set_xlabel("Kc")
        ax.set_ylabel("|final pan error| (deg)")
        note = ": the paper prints -16.4754 < Kc < 1.0164, but its lower bound is -a0/k" if abs(L - 0.48) < 1e-9 else ""
        ax.set_title(f"L = {L} s{note}")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "sweep.png"), dpi=100)
    print(os.path.join(args.out, "sweep.json"))


if __name__ == "__main__":
    main()
