#!/usr/bin/python3
"""Collects a parameter sweep (`gazelab sweep SWEEP.yaml --out OUT`): one table of every finished point's figures,
OUT/sweep.csv, and a report, OUT/sweep.html with its pictures in OUT/sweep_report/.

    sweep.py OUT [--quiet]

OUT/points.json is the plan; a point is finished when OUT/points/<name>/metrics.json exists (a point still running
or interrupted sits in points/<name>.partial/ and is left out). sweep.csv: `point`, the axes in the plan's order,
then every figure (figures.flatten) any finished point has, sorted; one row per finished point in index order.
Cells: true/false, integers as written, floats as repr() writes them (nan, inf, shortest round-trip), empty where a
point lacks a figure or it is null or a string. Nothing in it depends on where or how fast the points ran.

Exits 0 with points missing (collecting a partial sweep is normal), 2 when points.json is absent or malformed.
Needs Debian's python3-numpy and python3-matplotlib: run it with /usr/bin/python3.
"""

import argparse
import csv
import html
import io
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from figures import flatten  # noqa: E402

SEED = "seed"  # the axis that repeats a point with another random seed: averaged over, never plotted against
PLOT_CAP = 24  # at most this many figures are plotted when the plan names none
TABLE_FIGURES = 12  # the page's table shows this many of them


KINDS = {str: "a string", int: "an integer", list: "a list", dict: "an object"}


class SweepError(Exception):
    """The sweep's files cannot be read; the message names the file."""


def load_plan(out):
    """OUT/points.json, checked: sweep, axes and points (each with index, name and a value per axis)."""
    path = os.path.join(out, "points.json")
    try:
        with open(path) as f:
            plan = json.load(f)
    except FileNotFoundError:
        raise SweepError(f"{path}: no such file (is {out} a sweep's output folder?)") from None
    except (OSError, ValueError) as e:
        raise SweepError(f"{path}: not readable as JSON: {e}") from None

    def need(obj, key, kind, where):
        if not isinstance(obj, dict) or key not in obj:
            raise SweepError(f"{path}: {where} has no key '{key}'")
        if not isinstance(obj[key], kind) or isinstance(obj[key], bool):
            raise SweepError(f"{path}: '{key}' of {where} is not {KINDS[kind]}")
        return obj[key]

    need(plan, "sweep", str, "the plan")
    axes = need(plan, "axes", list, "the plan")
    if not all(isinstance(a, str) for a in axes):
        raise SweepError(f"{path}: 'axes' must list the swept keys' names")
    if not isinstance(plan.get("figures", []), list):
        raise SweepError(f"{path}: 'figures' of the plan is not a list")
    for i, point in enumerate(need(plan, "points", list, "the plan")):
        where = f"point {i}"
        need(point, "index", int, where)
        name = need(point, "name", str, where)
        values = need(point, "values", dict, f"point {name}")
        for axis in axes:
            if axis not in values:
                raise SweepError(f"{path}: 'values' of point {name} has no key '{axis}'")
    return plan


def load_points(out, plan):
    """The plan's points in index order, each with `figures`: its flattened metrics, None while unfinished."""
    points = []
    for p in sorted(plan["points"], key=lambda p: p["index"]):
        path = os.path.join(out, "points", p["name"], "metrics.json")
        figures = None
        if os.path.isfile(path):
            try:
                with open(path) as f:
                    figures = flatten(json.load(f))
            except (OSError, ValueError, TypeError) as e:
                raise SweepError(f"{path}: not a run's metrics: {e}") from None
        points.append({"index": p["index"], "name": p["name"], "values": p["values"], "figures": figures})
    return points


def cell(value):
    """One sweep.csv cell: the same text for the same value, whatever machine wrote the metrics."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def csv_figures(finished):
    """sweep.csv's figure columns: every figure a finished point has with a value other than a string, sorted."""
    return sorted({k for p in finished for k, v in p["figures"].items() if not isinstance(v, str)})


def write_atomic(path, text):
    tmp = path + ".partial"
    with open(tmp, "w", newline="") as f:
        f.write(text)
    os.replace(tmp, path)


def write_csv(path, axes, finished):
    columns = csv_figures(finished)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["point", *axes, *columns])
    for p in finished:
        figures = p["figures"]
        w.writerow([p["name"], *(cell(p["values"][a]) for a in axes),
                    *("" if isinstance(figures.get(c), str) else cell(figures.get(c)) for c in columns)])
    write_atomic(path, buf.getvalue())


def number(value, bools=False):
    """A figure's value as a float for a plot; None when it cannot be drawn (absent, NaN, a string, a bool unless
    bools)."""
    if isinstance(value, bool):
        return float(value) if bools else None
    if isinstance(value, (int, float)) and not math.isnan(value):
        return float(value)
    return None


def plotted_figures(plan, finished):
    """(figures to plot, figures the plan names that no finished point provides, how many varied before the cap).

    The plan's `figures` when it names some, else every numeric figure (bools excluded) that is not constant
    across the finished points, sorted, the first PLOT_CAP of them."""
    named = plan.get("figures") or []
    if named:
        have = [f for f in named if any(number(p["figures"].get(f), bools=True) is not None for p in finished)]
        return have, [f for f in named if f not in have], len(have)
    varying = []
    for key in csv_figures(finished):
        values = {number(p["figures"].get(key)) for p in finished} - {None}
        if len(values) >= 2:
            varying.append(key)
    return varying[:PLOT_CAP], [], len(varying)


def axis_values(finished, axis):
    """The distinct values an axis takes at the finished points: numbers sorted, anything else in plan order."""
    seen = []
    for p in finished:
        v = p["values"][axis]
        if not any(same(v, s) for s in seen):
            seen.append(v)
    return sorted(seen) if numeric(seen) else seen


def same(a, b):
    """Whether two axis values are the same value (true is not 1, 1 is not 1.0)."""
    return a == b and type(a) is type(b)


def numeric(values):
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def label(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def file_name(text):
    return re.sub(r"[^A-Za-z0-9._-]+", "_", text)


def save(fig, path):
    fig.savefig(path + ".partial", dpi=100, format="png")
    plt.close(fig)
    os.replace(path + ".partial", path)


def statistics(points, name):
    """(mean, min, max, count) of a figure over points (a point's seeds), None where none of them has it."""
    values = [v for v in (number(p["figures"].get(name), bools=True) for p in points) if v is not None]
    return (float(np.mean(values)), min(values), max(values), len(values)) if values else None


def plot_against(axis, finished, names, varying, path):
    """A grid with one small plot per figure against axis; one line per combination of the other varying axes,
    each the mean over seeds with a min-max band."""
    others = [a for a in varying if a not in (axis, SEED)]
    groups = {}
    for p in finished:
        groups.setdefault(tuple(label(p["values"][a]) for a in others), []).append(p)
    cols = min(4, len(names))
    rows = math.ceil(len(names) / cols)
    fig, axs = plt.subplots(rows, cols, figsize=(3.3 * cols, 2.6 * rows + 0.6), squeeze=False)
    for ax, name in zip(axs.flat, names):
        for i, pts in enumerate(groups.values()):
            xs = axis_values(pts, axis)
            stats = [(x, statistics([p for p in pts if same(p["values"][axis], x)], name)) for x in xs]
            stats = [(x, s) for x, s in stats if s]
            if not stats:
                continue
            x, (mean, low, high, n) = [s[0] for s in stats], zip(*(s[1] for s in stats))
            ax.plot(x, mean, "o-", ms=3, color=f"C{i % 10}")
            if max(n) > 1:
                ax.fill_between(x, low, high, color=f"C{i % 10}", alpha=0.2)
        ax.set_title(name, fontsize=8)
        ax.set_xlabel(axis, fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    for ax in axs.flat[len(names):]:
        ax.set_visible(False)
    title = f"The figures against {axis}"
    if SEED in varying and axis != SEED:
        title += " (mean over seeds, band: min to max)"
    fig.suptitle(title, fontsize=10)
    if others:
        handles = [Line2D([], [], color=f"C{i % 10}", marker="o", ms=3,
                          label=", ".join(f"{a} = {v}" for a, v in zip(others, combo)))
                   for i, combo in enumerate(groups)]
        fig.legend(handles=handles, loc="lower center", ncol=min(4, len(handles)), fontsize=7)
        fig.tight_layout(rect=(0, 0.04 + 0.03 * math.ceil(len(handles) / 4), 1, 1))
    else:
        fig.tight_layout()
    save(fig, path)


def plot_heat_map(name, rows_axis, cols_axis, finished, path):
    """The figure over the two varying axes (mean over seeds), the value in each cell. False: no point has it."""
    rows, cols = axis_values(finished, rows_axis), axis_values(finished, cols_axis)
    grid = np.full((len(rows), len(cols)), np.nan)
    for i, r in enumerate(rows):
        for j, c in enumerate(cols):
            s = statistics([p for p in finished if same(p["values"][rows_axis], r) and same(p["values"][cols_axis], c)],
                           name)
            if s:
                grid[i, j] = s[0]
    if np.all(np.isnan(grid)):
        return False
    fig, ax = plt.subplots(figsize=(1.0 + 0.9 * len(cols) + 1.5, 1.0 + 0.55 * len(rows) + 0.6))
    im = ax.imshow(np.ma.masked_invalid(grid), origin="lower", aspect="auto", cmap="viridis")
    fig.colorbar(im, ax=ax, label=name)
    ax.set_xticks(range(len(cols)), [label(c) for c in cols], fontsize=8)
    ax.set_yticks(range(len(rows)), [label(r) for r in rows], fontsize=8)
    ax.set_xlabel(cols_axis)
    ax.set_ylabel(rows_axis)
    low, high = np.nanmin(grid), np.nanmax(grid)
    for (i, j), v in np.ndenumerate(grid):
        if not np.isnan(v):
            bright = high > low and (v - low) / (high - low) > 0.6
            ax.text(j, i, f"{v:.3g}", ha="center", va="center", fontsize=7, color="black" if bright else "white")
    ax.set_title(name, fontsize=9)
    fig.tight_layout()
    save(fig, path)
    return True


def pictures(finished, axes, names, folder):
    """The sweep's PNGs in folder, [(file, caption)]; pictures of an earlier collect that are no longer made go."""
    os.makedirs(folder, exist_ok=True)
    made = []
    varying = [a for a in axes if len(axis_values(finished, a)) >= 2]
    if names:
        for axis in varying:
            if axis != SEED and numeric(axis_values(finished, axis)):
                file = file_name(f"against_{axis}.png")
                plot_against(axis, finished, names, varying, os.path.join(folder, file))
                made.append((file, f"The figures against {axis}"))
        pair = [a for a in varying if a != SEED]
        if len(pair) == 2:
            for name in names:
                file = file_name(f"heat_{name}.png")
                if plot_heat_map(name, pair[0], pair[1], finished, os.path.join(folder, file)):
                    made.append((file, f"{name} over {pair[0]} and {pair[1]}"
                                 + (" (mean over seeds)" if SEED in varying else "")))
    keep = {f for f, _ in made}
    for stale in os.listdir(folder):
        if stale.endswith(".png") and stale not in keep:
            os.remove(os.path.join(folder, stale))
    return made


def html_value(value):
    if isinstance(value, float):
        return "nan" if math.isnan(value) else f"{value:.4g}"
    return html.escape(cell(value))


def write_html(path, plan, points, names, absent, varied, pics, folder):
    finished = [p for p in points if p["figures"] is not None]
    missing = [p["name"] for p in points if p["figures"] is None]
    title = f"gazelab sweep: {plan['sweep']}"
    out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>",
           "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
           "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;"
           "font-size:13px}th{background:#f2f2f2}td.num{text-align:right;font-family:monospace}"
           "tr.missing td{color:#999}img{max-width:100%}figure{margin:1.5em 0}</style></head><body>",
           f"<h1>{html.escape(title)}</h1><p>"]
    for key in ("file", "scenario"):
        if plan.get(key):
            out.append(f"{key}: <code>{html.escape(str(plan[key]))}</code><br>")
    out.append(f"{len(finished)} of {len(points)} points finished"
               + (f"; missing: {html.escape(', '.join(missing))}" if missing else "")
               + ". Every figure of every point: <a href='sweep.csv'>sweep.csv</a>.</p>")
    if plan.get("figures"):
        out.append("<p>The figures the sweep file names.</p>")
    elif varied > len(names):
        out.append(f"<p>{varied} figures vary across the points; the first {len(names)} (alphabetical) are plotted, "
                   "the rest are in sweep.csv.</p>")
    else:
        out.append("<p>The figures that vary across the points.</p>")
    if absent:
        out.append(f"<p>No finished point has a number for {html.escape(', '.join(absent))}.</p>")
    shown = names if plan.get("figures") else names[:TABLE_FIGURES]
    out.append("<table id='points'><tr><th>point</th>" + "".join(
        f"<th>{html.escape(h)}</th>" for h in (*plan["axes"], *shown)) + "</tr>")
    for p in points:
        axes = "".join(f"<td>{html_value(p['values'][a])}</td>" for a in plan["axes"])
        if p["figures"] is None:
            out.append(f"<tr class='missing'><td>{html.escape(p['name'])}</td>{axes}"
                       f"<td colspan='{max(1, len(shown))}'>not finished</td></tr>")
            continue
        cells = "".join(f"<td class='num'>{'' if p['figures'].get(f) is None else html_value(p['figures'][f])}</td>"
                        for f in shown)
        out.append(f"<tr><td>{html.escape(p['name'])}</td>{axes}{cells}</tr>")
    out.append("</table><h2>Pictures</h2>")
    if not pics:
        out.append("<p>None: no axis takes two values at the finished points, or no figure varies.</p>")
    rel = os.path.relpath(folder, os.path.dirname(path))
    for file, caption in pics:
        src = html.escape(f"{rel}/{file}")
        out.append(f"<figure><img src='{src}' alt='{html.escape(caption)}'>"
                   f"<figcaption>{html.escape(caption)}</figcaption></figure>")
    out.append("</body></html>")
    write_atomic(path, "\n".join(out) + "\n")


def collect(out):
    """Writes OUT/sweep.csv and the report; returns (points, csv path, report path)."""
    plan = load_plan(out)
    points = load_points(out, plan)
    finished = [p for p in points if p["figures"] is not None]
    csv_path = os.path.join(out, "sweep.csv")
    write_csv(csv_path, plan["axes"], finished)
    names, absent, varied = plotted_figures(plan, finished)
    folder = os.path.join(out, "sweep_report")
    pics = pictures(finished, plan["axes"], names, folder)
    report = os.path.join(out, "sweep.html")
    write_html(report, plan, points, names, absent, varied, pics, folder)
    return points, csv_path, report


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="the sweep's output folder (gazelab sweep --out)")
    ap.add_argument("--quiet", action="store_true", help="print nothing unless it fails")
    args = ap.parse_args()
    try:
        points, csv_path, report = collect(args.out)
    except SweepError as e:
        print(f"sweep.py: {e}", file=sys.stderr)
        sys.exit(2)
    if not args.quiet:
        missing = [p["name"] for p in points if p["figures"] is None]
        print(f"sweep: {len(points) - len(missing)} of {len(points)} points finished; sweep.csv: {csv_path}; "
              f"report: {report}")
        if missing:
            print("missing: " + ", ".join(missing))


if __name__ == "__main__":
    main()
