"""Response metrics for gazelab runs, as ../shared/reference/metrics.md defines them.

Step response (python-control step_info / MATLAB stepinfo), oscillatory tracking (least-squares sine fit over whole
cycles), ground-truth tracking (OTB centre error and precision) and saccades (amplitude, duration, peak velocity).
Plain numpy; every function takes arrays and returns a dict of floats so it can go straight into metrics.json.
"""

import math

import numpy as np


def _crossing(t, y, level, start=0):
    """First time at or after index start where y reaches level (linear interpolation between samples)."""
    for k in range(max(start, 1), len(y)):
        a, b = y[k - 1], y[k]
        if (a - level) * (b - level) <= 0 and a != b:
            return t[k - 1] + (level - a) / (b - a) * (t[k] - t[k - 1])
        if a == level:
            return t[k - 1]
    return math.nan


def _tail_mean(y, final_fraction):
    """The mean of the last final_fraction of the samples (at least one): where a record ended."""
    return float(np.mean(y[-max(1, int(round(final_fraction * len(y)))):]))


def _since(t, y, t0):
    """The samples of y(t) at and after t0 with a finite value."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    keep = (t >= t0 - 1e-9) & np.isfinite(y)
    return t[keep], y[keep]


def step_info(t, y, t0=None, reference=None, final_fraction=0.1, settle=0.02):
    """Step-response figures of y(t) from t0 (default: the first sample).

    y_final is the mean of the last final_fraction of the record; the step is y_final - y(t0). Rise time is the
    10%-90% time, settling time the first time after which |y - y_final| stays within settle * |step|, overshoot
    is 100 (peak - y_final) / |step| measured in the step's direction, and steady_state_error is reference -
    y_final (reference defaults to y_final, so 0)."""
    t, y = _since(t, y, -math.inf if t0 is None else t0)
    if len(y) < 3:
        return {}
    y0 = y[0]
    y_final = _tail_mean(y, final_fraction)
    step = y_final - y0
    out = {"t0": float(t[0]), "y_initial": float(y0), "y_final": float(y_final), "final_fraction": final_fraction}
    if step == 0:
        return out
    sign = 1.0 if step > 0 else -1.0
    u = (y - y0) / step  # 0 at the start, 1 at the end
    t10 = _crossing(t, u, 0.1)
    t90 = _crossing(t, u, 0.9)
    out["rise_time"] = float(t90 - t10)
    band = settle * abs(step)
    outside = np.nonzero(np.abs(y - y_final) > band)[0]
    if len(outside) == 0:
        out["settling_time"] = 0.0
    elif outside[-1] == len(y) - 1:
        out["settling_time"] = math.nan
    else:
        k = outside[-1]
        level = y_final + math.copysign(band, y[k] - y_final)
        a, b = y[k], y[k + 1]
        tc = t[k] + (level - a) / (b - a) * (t[k + 1] - t[k]) if a != b else t[k + 1]
        out["settling_time"] = float(tc - t[0])
    k_peak = int(np.argmax((y - y0) * sign))
    out["peak"] = float(y[k_peak])
    out["peak_time"] = float(t[k_peak] - t[0])
    out["overshoot_pct"] = float(max(0.0, 100.0 * (y[k_peak] - y_final) * sign / abs(step)))
    ref = y_final if reference is None else reference
    out["steady_state_error"] = float(ref - y_final)
    return out


def fit_sine(t, x, f0):
    """Least-squares x = A sin(2 pi f0 t + phi) + c over the last whole number of cycles.
    Returns amplitude, phase (rad), offset, and the fitted window."""
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    ok = ~np.isnan(x)
    t, x = t[ok], x[ok]
    if len(t) < 2:  # nothing to fit (a run too short, or no value logged)
        return {}
    cycles = math.floor((t[-1] - t[0]) * f0 + 1e-9)
    if cycles < 1:
        return {}
    start = t[-1] - cycles / f0
    keep = t >= start - 1e-9
    t, x = t[keep], x[keep]
    w = 2 * math.pi * f0
    basis = np.column_stack([np.sin(w * t), np.cos(w * t), np.ones_like(t)])
    (a, b, c), *_ = np.linalg.lstsq(basis, x, rcond=None)
    return {"amplitude": float(math.hypot(a, b)), "phase": float(math.atan2(b, a)), "offset": float(c),
            "cycles": int(cycles), "from": float(t[0]), "to": float(t[-1])}


def oscillation(t, stimulus, response, f0, retinal_error=None):
    """Gain |Y(f0)/R(f0)|, phase lag (deg, response minus stimulus, wrapped) and lag time of response against
    stimulus, from sine fits over the same whole cycles; RMS of the retinal error over that window."""
    r = fit_sine(t, stimulus, f0)
    y = fit_sine(t, response, f0)
    if not r or not y or r["amplitude"] == 0:
        return {}
    phase = math.remainder(y["phase"] - r["phase"], 2 * math.pi)
    out = {"frequency_hz": f0, "gain": y["amplitude"] / r["amplitude"], "phase_deg": math.degrees(phase),
           "lag_ms": -phase / (2 * math.pi * f0) * 1000.0, "stimulus_amplitude": r["amplitude"],
           "response_amplitude": y["amplitude"], "cycles": r["cycles"], "from": r["from"], "to": r["to"]}
    if retinal_error is not None:
        t = np.asarray(t, float)
        e = np.asarray(retinal_error, float)
        sel = (t >= r["from"] - 1e-9) & ~np.isnan(e)
        out["rms_retinal_error"] = float(np.sqrt(np.mean(e[sel] ** 2))) if sel.any() else math.nan
    return out


def tracking(est_x, est_y, truth_x, truth_y, thresholds=(2, 5, 10)):
    """Centre-error statistics over frames with the target in view; lost frames (no estimate) count as misses
    in precision."""
    ex, ey, tx, ty = (np.asarray(a, float) for a in (est_x, est_y, truth_x, truth_y))
    in_view = ~np.isnan(tx) & ~np.isnan(ty)
    have = in_view & ~np.isnan(ex) & ~np.isnan(ey)
    err = np.hypot(ex[have] - tx[have], ey[have] - ty[have])
    n = int(in_view.sum())
    out = {"frames": n, "lost": int(n - have.sum())}
    if len(err):
        out.update(mean=float(err.mean()), median=float(np.median(err)), p95=float(np.percentile(err, 95)))
    for th in thresholds:
        out[f"precision_{th}px"] = float((err <= th).sum() / n) if n else math.nan
    return out


def error_summary(t, error, t0, final_fraction=0.1):
    """An error signal from t0 on: its mean over the last final_fraction of the record (where it ended, as
    step_info's y_final), its RMS and its largest magnitude; finite samples only."""
    _, e = _since(t, error, t0)
    if not len(e):
        return {"final": None, "rms": None, "max_abs": None}
    return {"final": _tail_mean(e, final_fraction), "rms": float(np.sqrt(np.mean(e ** 2))),
            "max_abs": float(np.max(np.abs(e)))}


def excursion(t, position, t0, final_fraction=0.1):
    """How far a joint went from where it was at t0: the signed largest excursion (peak), its size (max_abs: a
    joint that swings both ways, as in pursuit, goes this far either way), and where it ended (final: the mean of
    the last final_fraction of the record), all from its value at t0."""
    _, p = _since(t, position, t0)
    if not len(p):
        return {"peak": None, "max_abs": None, "final": None}
    d = p - p[0]
    peak = float(d[np.argmax(np.abs(d))])
    return {"peak": peak, "max_abs": abs(peak), "final": _tail_mean(d, final_fraction)}


SACCADE_VELOCITY = 30.0  # deg/s: EyeLink's default saccade velocity threshold (its "cognitive" parser setting)
SACCADE_ACCELERATION = 8000.0  # deg/s^2: the same parser's acceleration threshold
SACCADE_CRITERION = (f"a saccade: a movement faster than {SACCADE_VELOCITY:g} deg/s that accelerates beyond "
                     f"{SACCADE_ACCELERATION:g} deg/s^2 (EyeLink's default velocity and acceleration thresholds), "
                     "from and to where it falls under 10 deg/s, at least 0.5 deg; slower onsets are pursuit or "
                     "head movement. A log must resolve a saccade for it to count: at 30 Hz only a jump of over "
                     "9 deg within a frame reaches the threshold (uc9_servo_steps logs at 250 Hz for the main "
                     "sequence)")


def saccades(t, position, detect=SACCADE_VELOCITY, acceleration=SACCADE_ACCELERATION, rest=10.0, min_amplitude=0.5):
    """Saccades in a joint angle trace (deg): runs where |velocity| exceeds detect (deg/s), widened to where it
    falls below rest, kept when the movement accelerates beyond `acceleration` (deg/s^2) somewhere in it. The
    velocity threshold alone would call pursuit a saccade (the pendulum's pursuit reaches 80 deg/s); pursuit's
    onset is gentle where a saccade's is ballistic, as eye trackers' parsers tell them apart. Velocity is the
    backward difference between samples, so a sample's speed describes the interval that ends at it and the
    movement starts at the sample before; acceleration is the backward difference of that velocity. Returns start,
    duration, amplitude (signed), peak velocity and peak acceleration for each."""
    t = np.asarray(t, float)
    p = np.asarray(position, float)
    if len(t) < 3:
        return []
    v = np.zeros_like(p)
    v[1:] = np.diff(p) / np.diff(t)
    a = np.zeros_like(p)
    a[1:] = np.diff(v) / np.diff(t)
    fast = np.abs(v) > detect
    out = []
    k = 1
    while k < len(p):
        if not fast[k]:
            k += 1
            continue
        lo = k
        while lo > 1 and abs(v[lo - 1]) > rest and np.sign(v[lo - 1]) == np.sign(v[k]):
            lo -= 1
        hi = k
        while hi + 1 < len(p) and abs(v[hi + 1]) > rest and np.sign(v[hi + 1]) == np.sign(v[k]):
            hi += 1
        start, end = lo - 1, hi  # interval lo-1 .. hi covers every fast sample
        amp = p[end] - p[start]
        peak_acceleration = float(np.max(np.abs(a[lo:hi + 1])))
        if abs(amp) >= min_amplitude and peak_acceleration > acceleration:
            out.append({"start": float(t[start]), "duration": float(t[end] - t[start]), "amplitude": float(amp),
                        "peak_velocity": float(np.max(np.abs(v[lo:hi + 1]))),
                        "peak_acceleration": peak_acceleration})
        k = hi + 1
    return out


def human_main_sequence(amplitude_deg):
    """Bahill, Clark & Stark (1975): duration 2.2 ms/deg * A + 21 ms; peak velocity 600 (1 - exp(-A/6)) deg/s."""
    a = np.abs(np.asarray(amplitude_deg, float))
    return 2.2e-3 * a + 0.021, 600.0 * (1.0 - np.exp(-a / 6.0))
