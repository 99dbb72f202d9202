"""Metrics of a head that learns its own control (the Babybot's, Metta, Gasteratos & Sandini): how close its learned
inverse Jacobian comes to the simulator's, how well its saccades land before and after the map is learned, and how
much of the head's rotation its VOR cancels. Each reads log.csv's columns only."""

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
        trials[group].append({"onset_deg": float(gaze_error_deg[i]), "landing_deg": landing, "steps": steps})
    return trials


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
