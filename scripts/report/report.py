#!/usr/bin/python3
"""Builds a gazelab run's report: metrics.json, the pictures (matplotlib) and one report.html.

    report.py RUN_DIR                 metrics, pictures and report.html inside RUN_DIR
    report.py --metrics-only RUN_DIR  metrics.json alone (what a sweep point needs)
    report.py --out DIR RUN_A RUN_B   runs overlaid on the same axes, metrics side by side, in DIR

Needs Debian's python3-numpy, python3-matplotlib and python3-yaml: run it with /usr/bin/python3.
"""

import argparse
import csv
import html
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figures  # noqa: E402
import learning  # noqa: E402
import metrics  # noqa: E402
import ptz  # noqa: E402
from head import Head  # noqa: E402

CUES = ("motion", "color", "shape", "prediction")


class ReportError(Exception):
    """A run folder the report cannot read: the message names the file (and line) and what is wrong."""


def _complete_row(row, width):
    """Whether a log row holds one number per column (a row a killed run cut short does not)."""
    if len(row) != width:
        return False
    try:
        for v in row:
            float(v)
    except ValueError:
        return False
    return True


class Run:
    """One run folder: its resolved scenario, its head, its log columns as float arrays, its summary."""

    def __init__(self, path):
        self.path = path
        # The run's own name: report.py runs on RUN.partial before the run folder is renamed to RUN.
        self.name = os.path.basename(os.path.normpath(path)).removesuffix(".partial")
        with open(os.path.join(path, "scenario.yaml")) as f:
            self.scenario = yaml.safe_load(f)
        # What a run stopped before its end (killed, out of power) left out: said in the report, not a crash.
        self.missing = []
        log = os.path.join(path, "log.csv")
        with open(log, newline="") as f:
            rows = list(csv.reader(f))
        if not rows:
            raise ReportError(f"{log}: empty (the run was stopped before its first frame)")
        header, body = rows[0], rows[1:]
        if body and not _complete_row(body[-1], len(header)):
            # A run killed while it wrote a row leaves it cut short: the rows before it are whole.
            self.missing.append(f"the last row of log.csv (line {len(rows)}) is cut short and left out")
            body = body[:-1]
        for n, r in enumerate(body, start=2):
            if not _complete_row(r, len(header)):
                raise ReportError(f"{log}:{n}: expected {len(header)} numbers, as the header names")
        if not body:
            raise ReportError(f"{log}: no complete row (the run was stopped before its first frame)")
        self.columns = {h: np.array([float(r[i]) for r in body]) for i, h in enumerate(header)}
        summary = os.path.join(path, "summary.json")
        self.summary = json.load(open(summary)) if os.path.exists(summary) else {}
        if not self.summary:
            self.missing.insert(0, f"no summary.json: the run did not finish; the report covers its first "
                                   f"{self.columns['t'][-1]:.2f} s ({len(body)} rows)")
        self.head = Head.of_run(path)
        self.width, self.height, self.fy = Head.lens(self.head.dominant, self.scenario.get("cameras", {}))

    def has(self, *names):
        return all(n in self.columns and not np.all(np.isnan(self.columns[n])) for n in names)

    def logs(self, joint):
        """Whether the log has the joint's position column (a joint the head lacks, None, has none)."""
        return joint is not None and f"{joint}_pos" in self.columns

    def __getitem__(self, name):
        return self.columns[name]

    @property
    def t(self):
        return self.columns["t"]

    def controller(self):
        return self.scenario.get("controller", {}).get("type", "none")

    def closed_loop(self):
        """A controller that looks at the images (not none, not an open-loop script): step and tracking metrics."""
        return self.controller() not in ("none", "script")

    def stimulus(self):
        return self.scenario.get("stimulus", {}).get("type", "none")

    def start(self):
        return float(self.scenario.get("controller_start", 0.0))

    def step_onset(self):
        """When the stimulus steps (the step response is measured from then), or None: a step stimulus from the
        loop's start, a person stepping from its step_time. Other stimuli move on (pendulum, paths, jumps, walks):
        no step figures for them."""
        stimulus = self.scenario.get("stimulus") or {}
        if self.stimulus() == "step":
            return self.start()
        if self.stimulus() == "person" and stimulus.get("motion") == "step":
            return max(self.start(), float(stimulus.get("step_time", 0.0)))
        return None

    def cam(self, column):
        """The dominant camera's log column: cam("truth_x") is left_truth_x for uc9."""
        return f"{self.head.dominant['log_prefix']}_{column}"

    def visual_error_px(self):
        """Horizontal visual error of the dominant camera, pixels from the image centre (target right: positive)."""
        return self[self.cam("truth_x")] - 0.5 * (self.width - 1)

    def retinal_angle_deg(self):
        """Signed horizontal angle of the target off the dominant camera's axis, in the joints' sense (left
        positive)."""
        return -np.degrees(np.arctan2(self.visual_error_px(), self.fy))


def _gaze_label(joints):
    """'neck + left eye pan' for neck_pan and left_eye_pan."""
    stems = [j.removesuffix("_pan").replace("_", " ") for j in joints]
    return " + ".join(stems) + (" pan" if all(j.endswith("_pan") for j in joints) else "")


def eye_column(run, prefix, column):
    """An eye's learning column in log.csv: the dominant eye's unprefixed (map_samples), another's under its camera's
    log prefix (right_map_samples)."""
    return column if prefix == run.head.dominant["log_prefix"] else f"{prefix}_{column}"


def learning_eyes(run, *columns):
    """The log prefixes of the cameras (the dominant first) whose eyes log all these learning columns."""
    cameras = [run.head.dominant] + [c for c in run.head.cameras if c is not run.head.dominant]
    return [c["log_prefix"] for c in cameras if run.has(*(eye_column(run, c["log_prefix"], x) for x in columns))]


def eye_trials(run, prefix):
    """An eye's saccade trials (learning.saccade_trials), from its onset and map columns and its camera's truth gaze
    error."""
    return learning.saccade_trials(run[eye_column(run, prefix, "saccade_onset")],
                                   run[eye_column(run, prefix, "map_samples")], run[f"{prefix}_gaze_err_deg"],
                                   int((run.scenario.get("controller") or {}).get("map_min_samples", 40)))


def focal_px(run, prefix):
    """The focal length in rendered pixels of the camera logged under prefix."""
    camera = next(c for c in run.head.cameras if c["log_prefix"] == prefix)
    return Head.lens(camera, run.scenario.get("cameras", {}))[2]


def neck_shifts(run):
    """The run's gaze shifts for the neck (learning.neck_shifts: the eyes' mean pan after each neck_onset), or None
    where the log has no neck onsets or not every eye's pan."""
    eyes = [run.head.camera_joint_of(c["log_prefix"], "pan") for c in run.head.cameras]
    if not (run.has("neck_onset", "neck_map_samples") and np.any(run["neck_onset"] > 0.5) and eyes
            and all(run.logs(j) for j in eyes)):
        return None
    mean_pan = np.mean([run[f"{j}_pos"] for j in eyes], axis=0)
    ctrl = run.scenario.get("controller") or {}
    return learning.neck_shifts(run.t, run["neck_onset"], mean_pan, run["neck_map_samples"],
                                int(ctrl.get("neck_map_min_samples", 20)),
                                phase=run["neck_phase"] if run.has("neck_phase") else None)


def compute_metrics(run):
    m = {"run": run.name, "scenario": run.scenario.get("name", run.name)}
    if run.missing:
        m["incomplete"] = run.missing
    t = run.t
    gaze_joints = run.head.pan_chain()
    deviations = [(key, joint) for key, joint in (("eye_deviation_deg", run.head.camera_joint("pan")),
                                                   ("neck_deviation_deg", run.head.joint("neck", "pan")))
                  if run.logs(joint)]
    if run.closed_loop() and run.has(run.cam("truth_x")) and run.step_onset() is not None:
        t0 = run.step_onset()
        m["step_response"] = {"from_t": t0,
                              "visual_error_px": metrics.step_info(t, run.visual_error_px(), t0, reference=0.0)}
        # The eye goes out and comes back as the neck takes over, so its final value is near zero and its
        # overshoot, measured against that small step, is large by definition: read its peak instead.
        for key, joint in deviations:
            m["step_response"][key] = metrics.step_info(t, run[f"{joint}_pos"], t0)
    if run.closed_loop() and run.has(run.cam("truth_x")):
        # For any stimulus: where the gaze ended and how far the joints went, from the loop's start.
        m["gaze"] = {"from_t": run.start(), "visual_error_px": metrics.error_summary(t, run.visual_error_px(),
                                                                                     run.start())}
        for key, joint in deviations:
            m["gaze"][key] = metrics.excursion(t, run[f"{joint}_pos"], run.start())
    if (run.stimulus() == "pendulum" and run.closed_loop() and run.has(run.cam("truth_x"))
            and gaze_joints and all(run.logs(j) for j in gaze_joints)):
        length = float(run.scenario["stimulus"]["length"])
        f0 = math.sqrt(9.81 / length) / (2 * math.pi)
        gaze = sum(run[f"{j}_pos"] for j in gaze_joints)
        target = gaze + run.retinal_angle_deg()  # where the ball is, as a pan angle
        sel = t >= max(run.start(), 2.0)  # after the start-up transient
        m["oscillation"] = metrics.oscillation(t[sel], target[sel], gaze[sel], f0,
                                               retinal_error=run.retinal_angle_deg()[sel])
        m["oscillation"]["signal"] = f"gaze ({_gaze_label(gaze_joints)}) against target direction, deg"
    if run.has(run.cam("est_x"), run.cam("truth_x")):
        m["tracking"] = metrics.tracking(*(run[run.cam(c)] for c in ("est_x", "est_y", "truth_x", "truth_y")))
    ctrl = run.scenario.get("controller", {}) or {}
    if run.has("jacobian_error", "jacobian_samples"):
        m["learning"] = {"jacobian_error_at_steps": learning.jacobian_errors(run["jacobian_samples"],
                                                                             run["jacobian_error"])}
        # Each eye's own C (the dominant's from the unprefixed columns, as above).
        m["learning"]["eyes"] = {p: {"jacobian_error_at_steps": learning.jacobian_errors(
            run[eye_column(run, p, "jacobian_samples")], run[eye_column(run, p, "jacobian_error")])}
            for p in learning_eyes(run, "jacobian_samples", "jacobian_error")}
    if ctrl.get("saccades") and run.has("saccade_onset", "map_samples", run.cam("gaze_err_deg")):
        trials = learning.saccade_trials(run["saccade_onset"], run["map_samples"], run[run.cam("gaze_err_deg")],
                                         int(ctrl.get("map_min_samples", 40)))
        m["saccades_learned"] = learning.saccade_summary(trials)
        m["saccades_learned"]["trend"] = learning.landing_trend(learning.in_order(trials),
                                                                focal_px(run, run.head.dominant["log_prefix"]))
        m["saccades_learned"]["eyes"] = {}
        for p in learning_eyes(run, "saccade_onset", "map_samples"):
            if run.has(f"{p}_gaze_err_deg"):
                eye = eye_trials(run, p)
                m["saccades_learned"]["eyes"][p] = dict(learning.saccade_summary(eye),
                                                        trend=learning.landing_trend(learning.in_order(eye),
                                                                                     focal_px(run, p)))
    errors = {c["log_prefix"]: learning.gaze_error(t, run[f"{c['log_prefix']}_gaze_err_deg"], run.start() + 1.0)
              for c in run.head.cameras if run.has(f"{c['log_prefix']}_gaze_err_deg")}
    if any(e is not None for e in errors.values()):
        m["gaze_error"] = {p: e for p, e in errors.items() if e is not None}
    shifts = neck_shifts(run)
    if shifts is not None:
        m["neck_learned"] = learning.neck_summary(shifts)
        phase = np.nonzero(run["neck_phase"] > 0.5)[0] if run.has("neck_phase") else []
        m["neck_learned"]["phase_from_s"] = float(t[phase[0]]) if len(phase) else None
    pan = run.head.camera_joint("pan")
    disturbed = bool((run.scenario.get("disturbance") or {}).get("joint"))
    if disturbed and run.has("gyro_z", "retinal_slip_deg_s") and ctrl.get("vor") and run.logs(pan):
        eye_rate = np.gradient(run[f"{pan}_pos"], t)
        sines = (run.scenario.get("disturbance") or {}).get("sines") or [{}]
        window = (float(sines[0].get("start", 0.0)), float(sines[0].get("stop", t[-1])))
        m["vor"] = learning.vor(t, np.degrees(run["gyro_z"]), eye_rate, run["retinal_slip_deg_s"],
                                on_from=float(ctrl.get("vor_from", 0.0)) or None, window=window)
    if run.stimulus() == "person":
        prefixes = [c["log_prefix"] for c in run.head.cameras]
        m["nose"] = ptz.nose(run, prefixes)
        m["stereo"] = ptz.stereo(run, prefixes)
        m["tracking_3d"] = ptz.lag(run, prefixes)
        if ctrl.get("zoom_hold"):
            m["zoom"] = ptz.zoom(run, run.height)
        person = run.scenario.get("stimulus") or {}
        pan = run.head.camera_joint("pan")
        if person.get("motion") == "sine" and run.closed_loop() and run.logs(pan) and run.has("nose_truth_x"):
            target, _ = ptz.truth_direction(run)
            sel = t >= max(run.start(), float(person["period"]))  # after the first cycle
            m["oscillation"] = metrics.oscillation(t[sel], target[sel], run[f"{pan}_pos"][sel],
                                                   1.0 / float(person["period"]))
            m["oscillation"]["signal"] = f"{pan} against the nose's direction, deg"
    if run.controller() == "ptz":
        step_t = float((run.scenario.get("stimulus") or {}).get("step_time", 0.0))
        joints = [j["name"] for j in run.head.joints if j.get("axis") in ("pan", "tilt")]
        m["stability"] = ptz.stability(run, joints, max(run.start(), step_t))
        m["commands"] = ptz.commands(run, [c["log_prefix"] for c in run.head.cameras])
    found = []
    for joint in run.head.gaze_joints():
        if run.logs(joint):
            for s in metrics.saccades(t, run[f"{joint}_pos"]):
                s["joint"] = joint
                found.append(s)
    m["saccades"] = found
    if run.summary:
        m["real_time_factor"] = run.summary.get("real_time_factor")
    return m


LINESTYLES = ("-", "--", ":", "-.")
MARKERS = ("o", "s", "^", "D")


def _style(runs, run_index, element):
    """Line colour and style: in an overlay one colour per run across every panel (line styles tell a run's
    elements apart: its joints, its cues, truth and estimate); a single run's elements each get their own colour."""
    if len(runs) == 1:
        return {"color": f"C{element % 10}", "ls": "-"}
    return {"color": f"C{run_index % 10}", "ls": LINESTYLES[element % len(LINESTYLES)]}


def _suffix(runs, run):
    return "" if len(runs) == 1 else f" ({run.name})"


def empty_panels(fig):
    """The panels (axes) of a figure that show no data: no line with a finite point, no image, no scatter, no bar.
    A colour bar is no panel of its own."""
    empty = []
    for ax in fig.axes:
        if ax.get_label() == "<colorbar>":
            continue
        # Lines in data coordinates with a finite point (axhline and axvline, drawn in axes coordinates along one
        # axis, are guides, not data).
        has_line = any(ln.get_transform() is ax.transData and np.isfinite(np.asarray(ln.get_ydata(), float)).any()
                       for ln in ax.lines)
        if not (has_line or ax.images or ax.collections or ax.patches):
            empty.append(ax.get_title() or ax.get_ylabel() or "untitled")
    return empty


def _save(fig, path):
    """Writes the picture; returns its empty panels (empty_panels), which the page marks."""
    empty = empty_panels(fig)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return empty


def _deviating(runs):
    return "Eye and neck" if any(r.head.joint("neck", "pan") for r in runs) else "Eye"


def plot_deviations(runs, path):
    """The gaze joints' deviation from centre and, where the runs know the target (a simulated stimulus), the
    visual error below it."""
    with_error = any(r.has(r.cam("truth_x")) for r in runs)
    fig, axes = plt.subplots(2 if with_error else 1, 1, figsize=(8, 5.5 if with_error else 3.2), sharex=True,
                             squeeze=False)
    a = axes[0, 0]
    for i, run in enumerate(runs):
        for k, joint in enumerate(reversed(run.head.pan_chain())):  # the eye's own first
            a.plot(run.t, run[f"{joint}_pos"], label=joint.replace("_", " ") + _suffix(runs, run),
                   **_style(runs, i, k))
        if with_error and run.has(run.cam("truth_x")):
            axes[1, 0].plot(run.t, run.visual_error_px(), label="visual error" + _suffix(runs, run),
                            **_style(runs, i, 0))
    a.set_ylabel("deviation from centre (deg)")
    if with_error:
        axes[1, 0].set_ylabel("visual error (px)")
    axes[-1, 0].set_xlabel("t (s)")
    for ax in axes[:, 0]:
        ax.axhline(0, color="0.7", lw=0.8)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    a.set_title(f"{_deviating(runs)} deviation" + (", visual error (as Fig. 6)" if with_error else ""))
    return _save(fig, path)


def plot_reliabilities(runs, path):
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for i, run in enumerate(runs):
        for k, cue in enumerate(CUES):
            ax.plot(run.t, run[f"rel_{cue}"], label=cue + _suffix(runs, run), **_style(runs, i, k))
    ax.set_xlabel("t (s)")
    ax.set_ylabel("reliability")
    ax.set_ylim(0, 1)
    ax.set_title("Cue reliabilities (as Fig. 7)")
    ax.legend(fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_truth_estimate(runs, path):
    fig, (a, b) = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    for i, run in enumerate(runs):
        for ax, axis in ((a, "x"), (b, "y")):
            ax.plot(run.t, run[run.cam(f"truth_{axis}")], label="truth" + _suffix(runs, run), **_style(runs, i, 0))
            estimate = _style(runs, i, 1)
            if len(runs) == 1:
                estimate["ls"] = "--"
            ax.plot(run.t, run[run.cam(f"est_{axis}")], label="estimate" + _suffix(runs, run), **estimate)
            ax.set_ylabel(f"{run.head.dominant['name'].replace('_', ' ')} {axis} (px)")
            ax.legend(fontsize=8)
            ax.grid(alpha=0.3)
    b.set_xlabel("t (s)")
    a.set_title("Ground truth and tracker estimate")
    return _save(fig, path)


def plot_saliency(run, path):
    folder = os.path.join(run.path, "saliency")
    info = json.load(open(os.path.join(folder, "info.json")))
    names = ["frame"] + list(CUES) + ["result"]
    fig, axes = plt.subplots(1, len(names), figsize=(2.3 * len(names), 2.6))
    for ax, name in zip(axes, names):
        img = plt.imread(os.path.join(folder, f"{name}.png"))
        ax.imshow(img, cmap=None if name == "frame" else "gray", vmin=0, vmax=1)
        ax.set_xticks([])
        ax.set_yticks([])
        if name in CUES:
            r = info["reliability"][name]
            ax.set_title(f"{name}\nr = {r:.2f}", fontsize=9)
            ax.barh([-0.06 * img.shape[0]], [r * img.shape[1]], height=0.04 * img.shape[0], color="0.5",
                    clip_on=False)
        elif name == "result":
            ax.set_title(f"result\nmax = {info['result_max']:.2f}", fontsize=9)
        else:
            ax.set_title(f"frame, t = {info['t']:.2f} s", fontsize=9)
    fig.suptitle("Per-cue saliency maps and the result map (as Fig. 9)", fontsize=10)
    return _save(fig, path)


def plot_main_sequence(runs, all_metrics, path):
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.8))
    top = 1.0
    for i, (run, m) in enumerate(zip(runs, all_metrics)):
        for k, joint in enumerate(sorted({x["joint"] for x in m["saccades"]})):
            s = [x for x in m["saccades"] if x["joint"] == joint]
            amp = np.abs([x["amplitude"] for x in s])
            top = max(top, amp.max())
            style = {"color": _style(runs, i, k)["color"], "marker": MARKERS[k % len(MARKERS)] if len(runs) > 1
                     else "o", "ls": "none", "label": joint + _suffix(runs, run)}
            a.plot(amp, [1000 * x["duration"] for x in s], **style)
            b.plot(amp, [x["peak_velocity"] for x in s], **style)
    amps = np.linspace(0.5, top * 1.1, 100)
    dur, vp = metrics.human_main_sequence(amps)
    a.plot(amps, 1000 * dur, "k--", label="human: 2.2 ms/deg A + 21 ms")
    b.plot(amps, vp, "k--", label="human: 600 (1 - exp(-A/6 deg))")
    a.set_xlabel("amplitude (deg)")
    a.set_ylabel("duration (ms)")
    b.set_xlabel("amplitude (deg)")
    b.set_ylabel("peak velocity (deg/s)")
    for ax in (a, b):
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.suptitle("Saccade main sequence (" + metrics.SACCADE_CRITERION.split(" (")[0] + ")", fontsize=9)
    return _save(fig, path)


def plot_logpolar(run, path):
    """Fig. 2 and Fig. 4: the image, its cortical (rings x sectors) counterpart and that mapped back, the segmented
    region, and the object and background HS histograms."""
    folder = os.path.join(run.path, "colour")
    info = json.load(open(os.path.join(folder, "info.json")))
    names = [n for n in ("frame", "cortical", "retina", "segmented") if os.path.exists(os.path.join(folder, n + ".png"))]
    fig, axes = plt.subplots(1, len(names) + 2, figsize=(3 * (len(names) + 2), 3.2))
    titles = {"frame": "image", "cortical": "cortical (rings x sectors)", "retina": "log-polar, mapped back",
              "segmented": "segmented"}
    for ax, name in zip(axes, names):
        img = plt.imread(os.path.join(folder, name + ".png"))
        ax.imshow(img, cmap="gray", interpolation="nearest",
                  aspect="auto" if name == "cortical" else "equal")
        ax.set_title(titles[name], fontsize=9)
        ax.axis("off")
    for ax, key in zip(axes[len(names):], ("object", "background")):
        h = np.array(info[key])
        ax.imshow(h, cmap="viridis", aspect="auto", origin="lower", extent=(0, 1, 0, 360))
        ax.set_title(f"{key} histogram", fontsize=9)
        ax.set_xlabel("saturation")
        ax.set_ylabel("hue (deg)")
    fig.suptitle(f"t = {info['t']:.2f} s, {info['state']}, Bhattacharyya distance {info['distance']:.2f}", fontsize=9)
    return _save(fig, path)


def jacobian_axes(ax, title):
    """Fig. 8's axes: C's relative error against learning steps, with the issue's bounds (0.3 after 10 steps, dotted;
    0.1 after 200, dashed)."""
    ax.axhline(0.1, color="0.6", lw=0.8, ls="--")
    ax.axhline(0.3, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel("learning steps (40 ms)")
    ax.set_ylabel("relative error of C")
    ax.set_ylim(0, 1.05)
    ax.set_title(title)


def plot_jacobian(runs, path):
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for run in runs:
        ax.plot(run["jacobian_samples"], run["jacobian_error"], label=run.name)
    jacobian_axes(ax, "The inverse image Jacobian learned from C = 0 (as Fig. 8)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, path)


def plot_saccade_learning(run, path):
    """Saccade landing error against the trial number, and the dominant eye's map (Fig. 9): its recent training
    samples and its units' centres, coloured by the pan it asks for."""
    trials = learning.saccade_trials(run["saccade_onset"], run["map_samples"], run[run.cam("gaze_err_deg")],
                                     int((run.scenario.get("controller") or {}).get("map_min_samples", 40)))
    both = trials["before"] + trials["after"]
    learned = os.path.join(run.path, "learned.json")
    # The map's panel only where the run saved its learned state: no panel without data.
    with_map = os.path.exists(learned)
    fig, axes = plt.subplots(1, 2 if with_map else 1, figsize=(11 if with_map else 6, 4), squeeze=False)
    a = axes[0, 0]
    a.plot(range(len(both)), [x["landing_deg"] for x in both], ".", ms=3)
    a.axvline(len(trials["before"]), color="0.5", lw=0.8, ls="--", label="the map fires")
    a.set_xlabel("trial")
    a.set_ylabel("gaze error 3 steps after onset (deg)")
    a.set_title("Saccade landing error as the map learns")
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    if with_map:
        b = axes[0, 1]
        gas = json.load(open(learned))["eyes"][0]["map"]
        recent = gas.get("recent", [])
        if recent:
            xs = np.array([r["x"] for r in recent])
            ys = np.degrees([r["y"][0] for r in recent])
            sc = b.scatter(xs[:, 0], -xs[:, 1], c=ys, s=12, marker="+", cmap="coolwarm")
            fig.colorbar(sc, ax=b, label="pan to foveate (deg)")
        units = np.array([u["centre"] for u in gas.get("units", [])])
        if len(units):
            b.plot(units[:, 0], -units[:, 1], "o", mfc="none", mec="k", ms=6, label="unit centres")
        b.set_xlabel("retinal error x (px)")
        b.set_ylabel("retinal error y (px, up)")
        b.set_title("The saccade map (as Fig. 9)")
        b.legend(fontsize=8)
    return _save(fig, path)


def running_median(values, n=25):
    """The median of each value with the n - 1 before it (fewer at the start)."""
    return [float(np.median(values[max(0, i - n + 1):i + 1])) for i in range(len(values))]


def plot_development(run, path):
    """The paper's learning phases over one run: (a) each eye's C converging (Fig. 8), (b) each eye's saccade
    landing error trial by trial, dropping once its map fires, (c) where the neck learns, how soon the eyes come
    back to centre after a gaze shift, before and after the neck's map fires."""
    shifts = [s for s in (neck_shifts(run) or []) if s["moved"]]
    fig, axes = plt.subplots(1, 3 if shifts else 2, figsize=(15 if shifts else 11, 4), squeeze=False)
    a, b = axes[0, 0], axes[0, 1]
    for k, p in enumerate(learning_eyes(run, "jacobian_samples", "jacobian_error")):
        a.plot(run[eye_column(run, p, "jacobian_samples")], run[eye_column(run, p, "jacobian_error")],
               color=f"C{k}", label=f"{p} eye")
    jacobian_axes(a, "(a) the inverse Jacobian C (as Fig. 8)")
    for k, p in enumerate(learning_eyes(run, "saccade_onset", "map_samples")):
        if not run.has(f"{p}_gaze_err_deg"):
            continue
        trials = eye_trials(run, p)
        landing = [x["landing_deg"] for x in learning.in_order(trials)]
        b.plot(range(len(landing)), landing, ".", ms=2, color=f"C{k}", alpha=0.4)
        b.plot(range(len(landing)), running_median(landing), color=f"C{k}", label=f"{p} eye, median of 25")
        if trials["after"]:
            b.axvline(len(trials["before"]), color=f"C{k}", lw=0.8, ls="--", label=f"{p} eye's map fires")
    b.set_xlabel("trial")
    b.set_ylabel("gaze error 3 steps after onset (deg)")
    b.set_title("(b) saccade landing error as the maps learn")
    if shifts:
        c = axes[0, 2]
        n = np.arange(len(shifts))
        done = np.array([s["centring_time_s"] is not None for s in shifts])
        times = np.array([s["centring_time_s"] if s["centring_time_s"] is not None else math.nan for s in shifts])
        horizon = 3.0
        if done.any():
            c.plot(n[done], times[done], ".", ms=4, label="centred")
        if (~done).any():
            c.plot(n[~done], np.full((~done).sum(), horizon), "x", ms=4, color="C3",
                   label=f"not centred (within {horizon:g} s, before the next shift)")
        fired = [i for i, s in enumerate(shifts) if s["group"] == "map"]
        if fired:
            c.axvline(fired[0], color="0.4", lw=0.8, ls="--", label="the neck's map fires")
        c.set_xlabel("gaze shift")
        c.set_ylabel("eyes back within 2 deg of centre (s)")
        c.set_title("(c) the neck taking over the eyes' deviation")
    for ax in axes[0]:
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.suptitle("Development: the learning phases of one run", fontsize=10)
    return _save(fig, path)


def plot_slip(runs, path):
    fig, ax = plt.subplots(figsize=(8, 3.5))
    for run in runs:
        ax.plot(run.t, run["retinal_slip_deg_s"], lw=0.8, label=run.name)
        start = (run.scenario.get("controller") or {}).get("vor_from")
        if start:
            ax.axvline(float(start), color="0.4", ls="--", lw=0.8)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("retinal slip (deg/s)")
    ax.set_title("Retinal slip: the VOR off, then on (dashed line)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return _save(fig, path)


NOSE_FIGURES = (("search_window", "head", "nose_region"), ("lab_a_equalised", "and_image", "gradient_b"),
                ("kmeans", "nose_contour", "nose_tip"))


def plot_nose_stages(run, path):
    """Figs. 1-3 of the PTZ paper from one frame: the search window, the head and the nose region (Fig. 1); the
    colour segmentation (Fig. 2); k-means, the nose contour and its tip (Fig. 3)."""
    folder = os.path.join(run.path, "nose")
    fig, axes = plt.subplots(3, 3, figsize=(11, 9))
    for r, row in enumerate(NOSE_FIGURES):
        for c, name in enumerate(row):
            ax = axes[r, c]
            ax.axis("off")
            file = os.path.join(folder, name + ".png")
            if not os.path.exists(file):
                fig.delaxes(ax)  # a stage this frame did not reach: no blank panel
                continue
            img = plt.imread(file)
            ax.imshow(img if img.ndim == 2 else img[..., :3], cmap="gray" if img.ndim == 2 else None)
            ax.set_title(name.replace("_", " "), fontsize=9)
    return _save(fig, path)


def plot_ptz_tracking(runs, path):
    """Fig. 6 of the PTZ paper: the reference (the nose's direction) against each camera's pan and tilt."""
    run0 = runs[0]
    prefixes = [c["log_prefix"] for c in run0.head.cameras]
    fig, axes = plt.subplots(2, len(prefixes), figsize=(5 * len(prefixes), 5.5), squeeze=False, sharex=True)
    for col, p in enumerate(prefixes):
        for row, axis in enumerate(("pan", "tilt")):
            ax = axes[row, col]
            for i, run in enumerate(runs):
                joint = run.head.camera_joint_of(p, axis)
                if run.has(f"{p}_ref_{axis}_deg"):
                    ref = _style(runs, i, 1)
                    if len(runs) == 1:
                        ref["ls"] = "--"
                    ax.plot(run.t, run[f"{p}_ref_{axis}_deg"], lw=0.8,
                            label=f"reference ({run.name})" if len(runs) > 1 else "reference (nose)", **ref)
                if joint and run.logs(joint):
                    ax.plot(run.t, run[f"{joint}_pos"], lw=1.0, label=joint + _suffix(runs, run),
                            **_style(runs, i, 0))
            ax.set_ylabel(f"{axis} (deg)")
            ax.set_title(f"camera {p}: {axis}")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[1, col].set_xlabel("t (s)")
    return _save(fig, path)


def pictures(runs, all_metrics, folder):
    """Draws every picture the runs have data for; returns [(file, caption, empty panels)], the file relative to the
    report."""
    os.makedirs(folder, exist_ok=True)
    made = []

    def add(name, caption, draw):
        empty = draw(os.path.join(folder, name))
        made.append((os.path.join(os.path.basename(folder), name), caption, empty))

    if all(r.head.pan_chain() and r.has(*(f"{j}_pos" for j in r.head.pan_chain())) for r in runs):
        add("deviations.png", f"{_deviating(runs)} deviation from centre with the visual error (Fig. 6)",
            lambda p: plot_deviations(runs, p))
    if all(r.has("rel_motion") for r in runs):
        add("reliabilities.png", "Cue reliabilities over time (Fig. 7)", lambda p: plot_reliabilities(runs, p))
    if len(runs) == 1 and os.path.exists(os.path.join(runs[0].path, "saliency", "info.json")):
        add("saliency.png", "One frame's per-cue saliency maps beside the result map (Fig. 9)",
            lambda p: plot_saliency(runs[0], p))
    if all(r.has(r.cam("truth_x")) for r in runs) and any(r.has(r.cam("est_x")) for r in runs):
        add("truth_estimate.png", "Ground truth and estimate over time", lambda p: plot_truth_estimate(runs, p))
    if len(runs) == 1 and os.path.exists(os.path.join(runs[0].path, "colour", "info.json")):
        add("logpolar.png", "The log-polar picture and the colour model: an image, its cortical counterpart, the "
            "segmented region, object and background histograms (Figs. 2 and 4)", lambda p: plot_logpolar(runs[0], p))
    if all(r.has("jacobian_error", "jacobian_samples") for r in runs):
        add("jacobian.png", "Relative error of the learned inverse Jacobian against the simulator's (Fig. 8)",
            lambda p: plot_jacobian(runs, p))
    if (len(runs) == 1 and (runs[0].scenario.get("controller") or {}).get("saccades")
            and runs[0].has("saccade_onset", "map_samples") and any(runs[0]["saccade_onset"] > 0.5)):
        add("saccade_map.png", "Saccade landing error as the map learns; the map itself (Fig. 9)",
            lambda p: plot_saccade_learning(runs[0], p))
    if (len(runs) == 1 and runs[0].has("saccade_onset", "map_samples", runs[0].cam("gaze_err_deg"), "jacobian_samples",
                                       "jacobian_error") and any(runs[0]["saccade_onset"] > 0.5)):
        add("development.png", "The paper's learning phases: each eye's inverse Jacobian C (Fig. 8), each eye's "
            "saccade landing as its map learns, the eyes' return to centre after a gaze shift as the neck's map "
            "learns", lambda p: plot_development(runs[0], p))
    if all(r.has("retinal_slip_deg_s") and (r.scenario.get("controller") or {}).get("vor") for r in runs):
        add("slip.png", "Retinal slip with the VOR off and on", lambda p: plot_slip(runs, p))
    if len(runs) == 1 and os.path.exists(os.path.join(runs[0].path, "nose", "info.json")):
        add("nose_stages.png", "One frame's face and nose stages: the search window (Fig. 1), the colour segmentation "
            "(Fig. 2), k-means, the nose contour and tip (Fig. 3)", lambda p: plot_nose_stages(runs[0], p))
    if all(r.controller() == "ptz" for r in runs):
        add("ptz_tracking.png", "The nose's direction (reference) against each camera's pan and tilt (Fig. 6)",
            lambda p: plot_ptz_tracking(runs, p))
    if any(m["saccades"] for m in all_metrics):
        add("main_sequence.png", "Saccade durations and peak velocities against amplitude, with the human main "
            "sequence", lambda p: plot_main_sequence(runs, all_metrics, p))
    return made


def _fmt(v):
    if isinstance(v, float):
        return "nan" if math.isnan(v) else f"{v:.4g}"
    return html.escape(str(v))


def metric_rows(all_metrics):
    """(section, metric) -> [value per run], for the scalar metrics every table shows."""
    rows = {}

    def walk(section, block, flat):
        # Nested blocks (learning.eyes.left.jacobian_error_at_steps) join their keys into the section.
        for key, value in block.items():
            if isinstance(value, dict):
                walk(f"{section}.{key}", value, flat)
            else:
                flat.append((section, key, value))

    for i, m in enumerate(all_metrics):
        flat = []
        for section in ("step_response", "oscillation", "gaze", "tracking", "learning", "vor", "nose", "stereo",
                        "stability", "commands", "tracking_3d", "zoom"):
            walk(section, m.get(section, {}), flat)
        flat.append(("saccades", "count", len(m["saccades"])))
        for section, key, value in flat:
            rows.setdefault((section, key), [None] * len(all_metrics))[i] = value
    return rows


FIGURE_PATH = re.compile(r"[a-z_][a-z0-9_]*(?:\.[a-z0-9_]+)+")
# What a run without expect: shows first, section by section: the figures that say how it went.
HEADLINE = {"step_response.visual_error_px": ("settling_time", "overshoot_pct", "rise_time", "y_final"),
            "oscillation": ("gain", "phase_deg", "lag_ms", "rms_retinal_error_deg"),
            "tracking": ("mean", "precision_2px", "precision_5px", "lost"),
            "gaze.visual_error_px": ("final", "rms")}


def summary_rows(run, m):
    """The figures that matter for this run, [(figure, value, condition, why)]: each expectation of its scenario
    (the figures it names, the bound and the bound's reason), else the headline figures of what it measured."""
    flat = figures.flatten(m)
    rows = []
    for e in run.scenario.get("expect") or []:
        that = str(e.get("that", "")) if isinstance(e, dict) else str(e)
        why = str(e.get("why", "")) if isinstance(e, dict) else ""
        for name in dict.fromkeys(FIGURE_PATH.findall(that)):
            # A figure the run did not produce is shown as missing: the summary never hides a failing check.
            rows.append((name, flat[name] if name in flat else "missing", that, why))
    if rows:
        return rows
    for section, keys in HEADLINE.items():
        for k in keys:
            if f"{section}.{k}" in flat:
                rows.append((f"{section}.{k}", flat[f"{section}.{k}"], "", ""))
    if "saccades.count" in flat and flat["saccades.count"]:
        rows.append(("saccades.count", flat["saccades.count"], "", ""))
    return rows


def _flat_settings(node, prefix=""):
    """A scenario as dotted key -> value text, for telling runs apart."""
    out = {}
    if isinstance(node, dict):
        for k, v in node.items():
            out.update(_flat_settings(v, f"{prefix}{k}."))
    elif isinstance(node, list) and node and all(isinstance(v, dict) for v in node):
        for i, v in enumerate(node):
            out.update(_flat_settings(v, f"{prefix}{i}."))
    else:
        out[prefix.rstrip(".")] = json.dumps(node)
    return out


def differing_settings(runs):
    """The scenario keys whose values differ between runs (expectations and the name aside), in file order."""
    flats = [_flat_settings({k: v for k, v in r.scenario.items() if k not in ("name", "expect")}) for r in runs]
    keys = list(dict.fromkeys(k for f in flats for k in f))
    return [(k, [f.get(k, "") for f in flats]) for k in keys if len({f.get(k, "") for f in flats}) > 1]


def write_html(path, runs, all_metrics, pics):
    title = "gazelab report: " + ", ".join(r.name for r in runs)
    out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>",
           "<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto;color:#222}"
           "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;"
           "font-size:13px}th{background:#f2f2f2}td.num{text-align:right;font-family:monospace}"
           "img{max-width:100%}figure{margin:1.5em 0}</style></head><body>",
           f"<h1>{html.escape(title)}</h1>"]
    for r in runs:
        if r.missing:
            out.append(f"<p id='incomplete'><b>{html.escape(r.name)} is incomplete:</b> "
                       + "; ".join(html.escape(w) for w in r.missing) + ".</p>")
    out.append("<h2>Summary</h2>")
    for run, m in zip(runs, all_metrics):
        rows = summary_rows(run, m)
        if not rows:
            continue
        out.append(f"<table class='summary' data-run='{html.escape(run.name)}'><tr><th>figure</th><th>"
                   f"{html.escape(run.name)}</th><th>expected</th><th>why</th></tr>")
        for name, value, that, why in rows:
            out.append(f"<tr><td>{html.escape(name)}</td><td class='num'>{'' if value is None else _fmt(value)}</td>"
                       f"<td><code>{html.escape(that)}</code></td><td>{html.escape(why)}</td></tr>")
        out.append("</table>")
    if len(runs) > 1:
        diff = differing_settings(runs)
        out.append("<h2>What differs between the runs</h2><table id='differences'><tr><th>setting</th>" +
                   "".join(f"<th>{html.escape(r.name)}</th>" for r in runs) + "</tr>")
        for key, values in diff:
            out.append(f"<tr><td>{html.escape(key)}</td>" +
                       "".join(f"<td><code>{html.escape(v)}</code></td>" for v in values) + "</tr>")
        out.append("</table>" if diff else "</table><p>Nothing: the runs share every setting.</p>")
    out.append("<h2>Scenario</h2><table><tr><th></th>")
    out += [f"<th>{html.escape(r.name)}</th>" for r in runs]
    out.append("</tr>")
    for key in ("name", "head", "duration", "controller_start", "latency", "seed"):
        out.append(f"<tr><td>{key}</td>" + "".join(f"<td>{_fmt(r.scenario.get(key, ''))}</td>" for r in runs) + "</tr>")
    for key in ("stimulus", "cameras", "tracker", "controller"):
        out.append(f"<tr><td>{key}</td>" + "".join(
            f"<td><code>{html.escape(json.dumps(r.scenario.get(key, {})))}</code></td>" for r in runs) + "</tr>")
    out.append("<tr><td>lenses</td>" + "".join(
        "<td>" + "<br>".join(html.escape(line) for line in r.head.lens_lines(r.scenario.get("cameras", {}))) + "</td>"
        for r in runs) + "</tr>")
    out.append("<tr><td>video</td>" + "".join(
        f"<td><a href='{html.escape(os.path.relpath(os.path.join(r.path, 'video.avi'), os.path.dirname(path)))}'>"
        "video.avi</a></td>" if os.path.exists(os.path.join(r.path, "video.avi")) else "<td></td>" for r in runs)
        + "</tr></table>")
    out.append("<h2>Metrics</h2><p>Definitions: step response as python-control's step_info (y_final: mean of the "
               "last 10% of the record), only where the stimulus steps; oscillation from least-squares sine fits "
               "over whole cycles, only for a periodic stimulus; gaze: where the visual error ended and how far "
               "the joints went, for any stimulus; tracking against the simulator's ground truth (lost frames "
               "count as misses); " + html.escape(metrics.SACCADE_CRITERION) + ".</p>")
    out.append("<table id='metrics'><tr><th>section</th><th>metric</th>" +
               "".join(f"<th>{html.escape(r.name)}</th>" for r in runs) + "</tr>")
    for (section, key), values in metric_rows(all_metrics).items():
        cells = "".join(f"<td class='num' data-metric='{html.escape(section)}.{html.escape(key)}'>"
                        f"{'' if v is None else _fmt(v)}</td>" for v in values)
        out.append(f"<tr><td>{html.escape(section)}</td><td>{html.escape(key)}</td>{cells}</tr>")
    out.append("</table>")
    for i, m in enumerate(all_metrics):
        if m["saccades"]:
            out.append(f"<h3>Saccades: {html.escape(runs[i].name)}</h3><table><tr><th>joint</th><th>start (s)</th>"
                       "<th>amplitude (deg)</th><th>duration (ms)</th><th>peak velocity (deg/s)</th></tr>")
            for s in m["saccades"]:
                out.append(f"<tr><td>{s['joint']}</td><td class='num'>{s['start']:.3f}</td><td class='num'>"
                           f"{s['amplitude']:.2f}</td><td class='num'>{1000 * s['duration']:.1f}</td>"
                           f"<td class='num'>{s['peak_velocity']:.0f}</td></tr>")
            out.append("</table>")
    out.append("<h2>Pictures</h2>")
    for file, caption, empty in pics:
        out.append(f"<figure data-empty-panels='{html.escape(json.dumps(empty))}'>"
                   f"<img src='{html.escape(file)}' alt='{html.escape(caption)}'>"
                   f"<figcaption>{html.escape(caption)}</figcaption></figure>")
    out.append("</body></html>")
    tmp = path + ".partial"
    with open(tmp, "w") as f:
        f.write("\n".join(out) + "\n")
    os.replace(tmp, path)


def write_json(path, data):
    tmp = path + ".partial"
    with open(tmp, "w") as f:
        json.dump(figures.strict(data), f, indent=2, allow_nan=False)
        f.write("\n")
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="run folders")
    ap.add_argument("--out", help="where the report goes (default: the run folder; needed for several runs)")
    ap.add_argument("--metrics-only", action="store_true", help="write metrics.json alone: no pictures, no page")
    args = ap.parse_args()
    for path in args.runs:
        for needed in ("scenario.yaml", "log.csv"):
            if not os.path.exists(os.path.join(path, needed)):
                sys.exit(f"{path}: not a run folder: {needed} is missing")
    if len(args.runs) > 1 and not args.out:
        sys.exit("--out DIR is needed to compare several runs")
    try:
        runs = [Run(p) for p in args.runs]
    except ReportError as e:
        sys.exit(str(e))
    for r in runs:
        for what in r.missing:
            print(f"{r.path}: incomplete: {what}", file=sys.stderr)
    all_metrics = [compute_metrics(r) for r in runs]
    for run, m in zip(runs, all_metrics):
        # A scenario's expect: may name only catalogued figures: a figure written here must be listed there.
        missing = figures.uncatalogued(m, [c["log_prefix"] for c in run.head.cameras])
        if missing:
            sys.exit(f"report.py: {', '.join(missing)} not listed in {figures.CATALOGUE}: add them there")
    out = args.out or runs[0].path
    os.makedirs(out, exist_ok=True)
    if len(runs) == 1:
        write_json(os.path.join(out, "metrics.json"), all_metrics[0])
    else:
        write_json(os.path.join(out, "metrics.json"), all_metrics)
    if args.metrics_only:
        print(os.path.join(out, "metrics.json"))
        return
    pics = pictures(runs, all_metrics, os.path.join(out, "report"))
    write_html(os.path.join(out, "report.html"), runs, all_metrics, pics)
    print(os.path.join(out, "report.html"))


if __name__ == "__main__":
    main()
