#!/usr/bin/python3
"""Sums gcovr's per-file JSON summary into one line per module (src/<module>/ with include/gazelab/<module>/),
prints line and branch coverage, and exits 1 when a module's line coverage is under --min-line."""
import argparse
import json
import sys
from collections import defaultdict


def module_of(path):
    parts = path.split("/")
    if parts[0] == "src" and len(parts) > 2:
        return parts[1]
    if parts[:2] == ["include", "gazelab"] and len(parts) > 3:
        return parts[2]
    return parts[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("summary", help="gcovr --json-summary output")
    ap.add_argument("--min-line", type=float, default=85.0, help="the least line coverage of any module, in %%")
    args = ap.parse_args()
    with open(args.summary, encoding="utf-8") as f:
        files = json.load(f)["files"]
    sums = defaultdict(lambda: [0, 0, 0, 0])
    for entry in files:
        s = sums[module_of(entry["filename"])]
        s[0] += entry["line_covered"]
        s[1] += entry["line_total"]
        s[2] += entry["branch_covered"]
        s[3] += entry["branch_total"]
    pct = lambda a, b: 100.0 * a / b if b else 100.0
    print(f"{'module':<10} {'lines':>15} {'%':>6} {'branches':>15} {'%':>6}")
    low = []
    for name in sorted(sums):
        lc, lt, bc, bt = sums[name]
        print(f"{name:<10} {lc:>7}/{lt:<7} {pct(lc, lt):6.1f} {bc:>7}/{bt:<7} {pct(bc, bt):6.1f}")
        if pct(lc, lt) < args.min_line:
            low.append(f"{name} ({pct(lc, lt):.1f}%)")
    lc, lt, bc, bt = (sum(s[i] for s in sums.values()) for i in range(4))
    print(f"{'all':<10} {lc:>7}/{lt:<7} {pct(lc, lt):6.1f} {bc:>7}/{bt:<7} {pct(bc, bt):6.1f}")
    if low:
        print(f"coverage: line coverage under {args.min_line:g}% in {', '.join(low)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
