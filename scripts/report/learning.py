"""Metrics of a head that learns its own control (the Babybot's, Metta, Gasteratos & Sandini): how close its learned
inverse Jacobian comes to the simulator's, how well its saccades land before and after the map is learned (and how
their landing improves from the first trials to the last), how soon the eyes come back to centre after a gaze shift
as the neck learns, and how much of the head's rotation its VOR cancels. Each reads log.csv's columns only."""

import math

import numpy as np


def _finite(x):
    return [float(v) for v in x if not math.isnan(v)]


def jacobian_errors(samples, error):
    """Relative Frobenius error of the learned C at 10 and 200 learning steps, and at the end (None: never)."""
    out = {}
    for key, steps in (("10", 10), ("200", 200)):
        idx = np.nonzero((samples >= steps) & ~np.isnan(error))[0]
        out[key] = float(error[idx[0]]) if len(idx) else None
    valid = _finite(error)
    out["final"] = valid[-1] if valid else None
    return out


def saccade_trials(onset, map_samples, gaze_error_deg, min_map_samples, foveated_deg=1.0, landing_steps=3,
                   horizon=50):
    """Per trial (a frame with saccade_onset = 1): the gaze error `landing_steps` frames later and the frames until
    it falls below foveated_deg (None: not within horizon). Split into before the map fires (fewer samples than
    min_map_samples at onset) and after."""
    trials = {"before": [], "after": []}
    for i in np.nonzero(onset > 0.5)[0]:
        if i + landing_steps >= len(gaze_error_deg):
            continue
        steps = None
        for k in range(i, min(i + horizon, len(gaze_error_deg))):
            if gaze_error_deg[k] < foveated_deg:
                steps = k - i
                break
        landing = float(gaze_error_deg[i + landing_steps])
        group = "after" if map_samples[i] >= min_map_samples else "before"
        trials[group].append({"frame": int(i), "onset_deg": float(gaze_error_deg[i]), "landing_deg": landing,
                              "steps": steps})
    return trials


def in_order(trials):
    """saccade_trials' trials, before and after the map fires, in the order they ran."""
    return sorted(trials["before"] + trials["after"], key=lambda x: x["frame"])


def landing_trend(trials, focal_px, n=100):
    """How the landing error changed over the run: its median over the first n trials in order (in_order) and over
    the last n (fewer when there are fewer; they overlap below 2n trials), in deg and in pixels at focal length
    focal_px (f tan(deg)), and the last median over the first (below 1: the saccades learned to land; null: no
    trials, or a first median of 0)."""
    landing = np.array([x["landing_deg"] for x in trials], float)

    def one(part):
        if not len(part):
            return {"trials": 0}
        return {"trials": len(part), "landing_error_deg": {"median": float(np.median(part))},
                "landing_error_px": {"median": float(np.median(focal_px * np.tan(np.radians(part))))}}

    first, last = one(landing[:n]), one(landing[-n:] if len(landing) else landing)
    ratio = None
    if len(landing) and first["landing_error_deg"]["median"] > 0:
        ratio = last["landing_error_deg"]["median"] / first["landing_error_deg"]["median"]
    return {"first": first, "last": last, "ratio": ratio}


def saccade_summary(trials, within_steps=3):
    def one(group):
        if not group:
            return {"trials": 0}
        landing = np.array([g["landing_deg"] for g in group])
        steps = np.array([g["steps"] if g["steps"] is not None else np.inf for g in group])
        return {"trials": len(group),
                "landing_error_deg": {"median": float(np.median(landing)), "p90": float(np.percentile(landing, 90))},
                "steps_to_foveate": {"median": float(np.median(steps)) if np.isfinite(np.median(steps)) else None},
                f"foveated_within_{within_steps}_steps": float(np.mean(steps <= within_steps))}
    return {"before": one(trials["before"]), "after": one(trials["after"])}


def gaze_error(t, error_deg, from_t, within_deg=2.0):
    """A camera's truth gaze error (deg, the angle between its axis and the target) from from_t on: its median
    (NaN frames left out) and the share of frames within within_deg (NaN frames count as outside); None: no
    frames."""
    sel = t >= from_t
    if not sel.any():
        return None
    e = error_deg[sel]
    valid = e[~np.isnan(e)]
    return {"median_deg": float(np.median(valid)) if len(valid) else None,
            f"within_{within_deg:g}deg": float(np.mean(np.nan_to_num(e, nan=np.inf) <= within_deg))}


def neck_shifts(t, onset, eye_pan_mean, neck_map_samples, min_map_samples, phase=None, window=10, moved_deg=3.0,
                centred_deg=2.0, horizon_s=3.0):
    """Per gaze shift (a frame with neck_onset = 1, from the third phase on where phase is given): whether the eyes
    moved off centre (their mean pan beyond moved_deg within `window` frames from onset) and, for one that did, the
    seconds from onset until that mean falls within centred_deg after its peak: the neck taking over the eyes'
    deviation (None: not within horizon_s, or not before the next onset). group: "pd" while the neck's map has
    fewer than min_map_samples samples at onset, "map" from then on."""
    onsets = np.nonzero(onset > 0.5)[0]
    if phase is not None:
        onsets = onsets[phase[onsets] > 0.5]
    shifts = []
    for n, i in enumerate(onsets):
        end = onsets[n + 1] if n + 1 < len(onsets) else len(t)
        dev = np.abs(eye_pan_mean[i:min(i + window, len(t))])
        peak = float(np.nanmax(dev)) if np.isfinite(dev).any() else math.nan
        shift = {"frame": int(i), "t": float(t[i]), "peak_deg": peak, "moved": bool(peak > moved_deg),
                 "group": "map" if neck_map_samples[i] >= min_map_samples else "pd", "centring_time_s": None}
        if shift["moved"]:
            for k in range(i + int(np.nanargmax(dev)), end):
                if t[k] - t[i] > horizon_s:
                    break
                if abs(eye_pan_mean[k]) <= centred_deg:
                    shift["centring_time_s"] = round(float(t[k] - t[i]), 6)  # whole frames, not t's rounding
                    break
        shifts.append(shift)
    return shifts


def neck_summary(shifts):
    """neck_shifts' moved shifts by group: how many, how many centred, their median centring time (s)."""
    out = {}
    for group in ("pd", "map"):
        moved = [s for s in shifts if s["moved"] and s["group"] == group]
        times = [s["centring_time_s"] for s in moved if s["centring_time_s"] is not None]
        out[group] = {"shifts": len(moved), "centred": len(times),
                      "centring_time_s": {"median": float(np.median(times)) if times else None}}
    return out


def vor(t, head_rate, eye_rate, slip, on_from=None, window=(0.0, math.inf)):
    """The VOR's gain (-eye velocity against the head's rotation rate, least squares through 0) and the RMS
    retinal slip (deg/s), within the window (s) where the head is turned. on_from: split the window at that time
    into off (before) and on (after)."""
    inside = (t >= window[0]) & (t < window[1])
    ok = ~np.isnan(head_rate) & ~np.isnan(eye_rate) & inside
    out = {}
    sel = ok & (t >= on_from) if on_from is not None else ok
    den = float(np.sum(head_rate[sel] ** 2))
    out["gain"] = float(-np.sum(eye_rate[sel] * head_rate[sel]) / den) if den > 0 else None
    good = ~np.isnan(slip) & inside
    if on_from is not None:
        off = good & (t < on_from)
        on = good & (t >= on_from)
        out["slip_rms_off_deg_s"] = float(np.sqrt(np.mean(slip[off] ** 2))) if off.any() else None
        out["slip_rms_on_deg_s"] = float(np.sqrt(np.mean(slip[on] ** 2))) if on.any() else None
    else:
        out["slip_rms_deg_s"] = float(np.sqrt(np.mean(slip[good] ** 2))) if good.any() else None
    return out
