#!/usr/bin/python3
"""The README's speed table: every head's main scenario through the whole stack beside that head's floor, from
gazelab_bench's HeadVsFloor benchmarks (best of N each, in one run). Runs the benchmark (or reads its JSON with
--json), prints the table and, with --write, puts it in README.md between the bench-table markers.

    scripts/bench_table.py [--bench build/tests/bench/gazelab_bench] [--json FILE] [--write]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BEGIN = "<!-- bench-table: scripts/bench_table.py --write regenerates it -->"
END = "<!-- /bench-table -->"
STAGES = ["physics", "render", "track", "vergence", "control", "log", "video"]


def run_bench(bench):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "bench.json")
        subprocess.run([bench, "--benchmark_filter=HeadVsFloor", "--benchmark_format=console",
                        "--benchmark_out_format=json", "--benchmark_out=" + out], check=True)
        with open(out) as f:
            return json.load(f)


def table(results):
    rows = []
    for b in results["benchmarks"]:
        if not b["name"].startswith("BM_HeadVsFloor/"):
            continue
        scenario = b["name"].split("/")[1]
        stages = " / ".join("%.2f" % b["ms_" + s] if "ms_" + s in b else "-" for s in STAGES)
        rows.append("| `%s` | %.1fx | %.1fx | %.1fx | %+.0f%% | %s |" %
                    (scenario, b["rtf_stack"], b["rtf_stack_loop"], b["rtf_floor"], b["overhead_pct"], stages))
    if not rows:
        sys.exit("bench_table.py: no HeadVsFloor results in the benchmark's output")
    context = results.get("context", {})
    head = [
        "| scenario | whole run | its loop | floor | loop over floor | ms a frame: " + " / ".join(STAGES) + " |",
        "|---|---|---|---|---|---|",
    ]
    note = "Measured on %s (%s CPUs) by `scripts/bench_table.py --write`, real-time factors, best of each row's runs." % (
        context.get("host_name", "?"), context.get("num_cpus", "?"))
    return "\n".join([note, ""] + head + rows)


def write_readme(text):
    path = os.path.join(ROOT, "README.md")
    with open(path) as f:
        readme = f.read()
    if BEGIN not in readme or END not in readme:
        sys.exit("bench_table.py: %s has no bench-table markers (%s ... %s)" % (path, BEGIN, END))
    before, rest = readme.split(BEGIN, 1)
    _, after = rest.split(END, 1)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(before + BEGIN + "\n" + text + "\n" + END + after)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", default=os.path.join(ROOT, "build/tests/bench/gazelab_bench"))
    ap.add_argument("--json", help="read this benchmark output instead of running the benchmark")
    ap.add_argument("--write", action="store_true", help="put the table in README.md")
    args = ap.parse_args()
    if args.json:
        with open(args.json) as f:
            results = json.load(f)
    else:
        results = run_bench(args.bench)
    text = table(results)
    print(text)
    if args.write:
        write_readme(text)


if __name__ == "__main__":
    main()
