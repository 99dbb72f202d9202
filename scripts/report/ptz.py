"""Metrics of the PTZ stereo rig (the PTZ nose-tracking paper): how close each camera's nose estimate comes to the
truth on frontal frames, how well the nose is triangulated, how the P loop around the identified plant behaves
against its computed stability interval, and how far the cameras lag the person. Each reads log.csv's columns."""

import math

import numpy as np

FRONTAL_DEG = 20.0  # a face turned less than this from a camera counts as frontal to it
PROFILE_DEG = 60.0  # and more than this as profile


def _share(mask, of):
    n = int(np.count_nonzero(of))
    return float(np.count_nonzero(mask & of)) / n if n else None


def _stats(x):
    x = x[~np.isnan(x)]
    if not len(x):
        return {"median": None, "p90": None}
    return {"median": float(np.median(x)), "p90": float(np.percentile(x, 90))}


def nose(run, prefixes):
    """Per camera: on frontal frames with the nose in view, the share whose estimate lies within 4 px of the truth
    (a miss counts as outside), the error's median and p90; on profile frames the share with any estimate."""
    out, hits = {}, []
    for p in prefixes:
        if not run.has(f"{p}_truth_x", f"{p}_face_angle_deg"):
            continue
        err = np.hypot(run[f"{p}_est_x"] - run[f"{p}_truth_x"], run[f"{p}_est_y"] - run[f"{p}_truth_y"])
        seen = ~np.isnan(run[f"{p}_truth_x"])
        angle = run[f"{p}_face_angle_deg"]
        frontal = seen & (angle < FRONTAL_DEG)
        profile = seen & (angle > PROFILE_DEG)
        within = ~np.isnan(err) & (err <= 4.0)
        block = {"frontal_frames": int(np.count_nonzero(frontal)), "within_4px": _share(within, frontal),
                 **{f"error_px_{k}": v for k, v in _stats(np.where(frontal, err, np.nan)).items()},
                 "profile_frames": int(np.count_nonzero(profile)),
                 "profile_found": _share(~np.isnan(err), profile)}
        out[p] = block
        hits.append(within[frontal])
    if hits:
        n = sum(len(h) for h in hits)
        out["within_4px"] = float(sum(np.count_nonzero(h) for h in hits)) / n if n else None
    return out


def stereo(run, prefixes):
    """Triangulated nose against the truth, |error| / distance, on frames where both cameras gave one and the face
    is frontal to both (the nose tip is defined on a frontal face; `all_` prefixes the figures over every frame
    with a point): for the point the controller used (est) and for both forms (par: eqs. 3-6 on raw pixels; gen:
    the two rays)."""
    if not run.has("nose_truth_x"):
        return {}
    truth = np.stack([run[f"nose_truth_{a}"] for a in "xyz"], axis=1)
    dist = np.linalg.norm(truth, axis=1)
    frontal = np.ones(len(dist), bool)
    for p in prefixes:
        if run.has(f"{p}_face_angle_deg"):
            frontal &= run[f"{p}_face_angle_deg"] < FRONTAL_DEG
    out = {}
    p = np.stack([run[f"nose_est_{a}"] for a in "xyz"], axis=1) if run.has("nose_est_x") else None
    if p is not None:
        rel = np.linalg.norm(p - truth, axis=1) / dist
        rel = rel[~np.isnan(rel)]
        out["all_frames"] = int(len(rel))
        out["all_within_2pct"] = float(np.mean(rel <= 0.02)) if len(rel) else None
    dist = np.where(frontal, dist, np.nan)
    for key in ("est", "par", "gen"):
        cols = [f"nose_{key}_{a}" for a in "xyz"]
        if not run.has(*cols):
            continue
        p = np.stack([run[c] for c in cols], axis=1)
        rel = np.linalg.norm(p - truth, axis=1) / dist
        rel = rel[~np.isnan(rel)]  # frontal frames with a point
        name = "" if key == "est" else {"par": "parallel_", "gen": "general_"}[key]
        out[f"{name}frames"] = int(len(rel))
        out[f"{name}rel_error_p90"] = float(np.percentile(rel, 90)) if len(rel) else None
        out[f"{name}within_2pct"] = float(np.mean(rel <= 0.02)) if len(rel) else None
    return out


def commands(run, prefixes):
    """What reached the drive, frame by frame: the frames on which the safety layer had stopped it (its commands
    went stale: the rig's stale_after_ms), and per camera the frames whose command was the last one held through a
    tracker's miss (the controller's hold_s) or none at all (a miss past the hold)."""
    out = {}
    if run.has("safety_stopped"):
        out["stopped_frames"] = int(np.count_nonzero(run["safety_stopped"] > 0.5))
    for p in prefixes:
        if run.has(f"{p}_held"):
            held = run[f"{p}_held"]
            out[f"{p}_held_frames"] = int(np.count_nonzero(held > 0.5))
            out[f"{p}_unsent_frames"] = int(np.count_nonzero(np.isnan(held) & (run.t >= run.start())))
    return out


def growth_rate(t, axes, t0, window=4.0):
    """How fast the loop's motion grows (> 0) or dies (< 0), 1/s: the log of the envelope of the axes' speed (its
    running maximum over `window` seconds, longer than the loop's oscillation period) fitted by a line over the
    second half of the record after t0. Oscillation or drift alike. None when the record ends before it says (fewer
    than 4 frames after t0: a run that stops at or just after its step)."""
    sel = t >= t0
    if np.count_nonzero(sel) < 4:
        return None
    ts = t[sel][1:]
    speed = np.sqrt(sum(np.nan_to_num(np.diff(a[sel])) ** 2 for a in axes)) / np.diff(t[sel])
    dt = float(np.median(np.diff(ts)))
    w = max(1, int(round(window / dt)))
    env = np.array([speed[max(0, i - w + 1):i + 1].max() for i in range(len(speed))])
    half = ts >= ts[0] + 0.5 * (ts[-1] - ts[0])
    y = np.log(np.maximum(env[half], 1e-12))
    if np.all(env[half] <= 1e-12):
        return -math.inf  # nothing moves any more
    return float(np.polyfit(ts[half], y, 1)[0])


def stability(run, joints, t0, limit_deg=150.0):
    """The P gain and its computed intervals (logged by the controller), and what the run did with it: the decay
    rate of the pan and tilt motion, converging (it dies away, no axis driven to its stops),
    settled (converging and still within 0.5 deg over the last 10%), and the dominant pan's level against the
    reference (the type-0 loop settles at G(0) Kc / (1 + G(0) Kc) of it)."""
    if not run.has("kc"):
        return {}
    first = {k: float(run[k][0]) for k in ("kc", "kc_lower", "kc_upper", "kc_lower_sampled", "kc_upper_sampled",
                                           "plant_dc_gain")}
    out = {"kc": first["kc"], "lower": first["kc_lower"], "upper": first["kc_upper"],
           "lower_sampled": first["kc_lower_sampled"], "upper_sampled": first["kc_upper_sampled"]}
    t = run.t
    axes = [run[f"{j}_pos"] for j in joints if run.logs(j)]
    if not axes:
        return out
    rate = growth_rate(t, axes, t0)
    saturated = any(np.nanmax(np.abs(a)) > limit_deg for a in axes)
    out["growth_rate_per_s"] = rate
    out["saturated"] = bool(saturated)
    if rate is None:
        # The record ends at or just after the step: whether the loop converges is not known (null).
        out.update({"lost": None, "final_ripple_deg": None, "converging": None, "settled": None})
    else:
        tail = t >= t[-1] - 0.1 * (t[-1] - t0)
        # A loop that lost its target holds still: that is no convergence (a missed frame here and there is not lost).
        refs = [c for c in run.columns if c.endswith("_ref_pan_deg")]
        lost = any(np.mean(np.isnan(run[c][tail])) > 0.5 for c in refs)
        ripple = max(float(np.nanmax(a[tail]) - np.nanmin(a[tail])) for a in axes)
        out.update({"lost": bool(lost), "final_ripple_deg": ripple})
        out["converging"] = bool(rate < 0.0 and not saturated and not lost)
        out["settled"] = bool(out["converging"] and ripple < 0.5)
    g0 = first["plant_dc_gain"]
    if not math.isnan(g0) and not math.isnan(first["kc"]):
        kc = first["kc"]
        out["level_expected"] = g0 * kc / (1.0 + g0 * kc)
    return out


def _lag(t, ref, q, max_lag=2.0):
    """The lag (s) of q behind ref at the peak of their cross-correlation, and the rms of ref - q (deg)."""
    ok = ~np.isnan(ref) & ~np.isnan(q)
    if np.count_nonzero(ok) < 20:
        return {}
    a, b = ref[ok] - np.mean(ref[ok]), q[ok] - np.mean(q[ok])
    dt = float(np.median(np.diff(t)))
    corr = [np.dot(a[:len(a) - s], b[s:]) for s in range(int(max_lag / dt))]
    return {"lag_s": float(np.argmax(corr) * dt), "rms_error_deg": float(np.sqrt(np.mean((ref[ok] - q[ok]) ** 2)))}


def lag(run, prefixes):
    """Per camera the share of frames with the nose in its image (and the share with it in both); the dominant
    camera's pan and tilt against the nose's true direction: lag and rms error."""
    out, shares = {}, []
    for p in prefixes:
        if run.has(f"{p}_truth_x"):
            seen = ~np.isnan(run[f"{p}_truth_x"])
            out[f"{p}_in_view"] = float(np.mean(seen))
            shares.append(seen)
    if shares:
        out["in_view_all"] = float(np.mean(np.logical_and.reduce(shares)))
    if run.has("nose_truth_x"):
        pan, tilt = truth_direction(run)
        for axis, ref in (("pan", pan), ("tilt", tilt)):
            joint = run.head.camera_joint(axis)
            if run.logs(joint):
                out.update({f"{axis}_{k}": v for k, v in _lag(run.t, ref, run[f"{joint}_pos"]).items()})
    return out


APPROACH_S = 4.0  # the zoom's first approach to the face's size, left out of the zoom figures


def zoom(run, height):
    """The zoom hold's figures: the face's height (the dominant tracker's head box) as a share of the image height
    on frames with a face found after the first APPROACH_S seconds, its median and its spread (90th over 10th
    percentile: 1 holds the size exactly); and the dominant camera's field of view at the farthest tenth of the
    person's distances over that at the nearest tenth (a zoom that follows the distance narrows it far away)."""
    p = run.head.dominant["log_prefix"]
    if not run.has("face_h", "face_found", f"{p}_zoom_fovy_deg", "nose_truth_z"):
        return {}
    sel = (run.t >= run.start() + APPROACH_S) & (run["face_found"] > 0.5)
    share = run["face_h"][sel] / float(height)
    out = {}
    if len(share) >= 10:
        lo, hi = np.percentile(share, [10, 90])
        out.update({"face_share_median": float(np.median(share)), "face_share_spread": float(hi / lo)})
    late = run.t >= run.start() + APPROACH_S
    z, fovy = run["nose_truth_z"][late], run[f"{p}_zoom_fovy_deg"][late]
    ok = ~np.isnan(z) & ~np.isnan(fovy)
    if np.count_nonzero(ok) >= 20:
        near, far = np.percentile(z[ok], [10, 90])
        out["fovy_far_over_near"] = float(np.median(fovy[ok][z[ok] >= far]) / np.median(fovy[ok][z[ok] <= near]))
    return out


def truth_direction(run):
    """The nose's direction from the rig frame's origin (the dominant camera's optical centre, on its pan and tilt
    axes), as that camera's pan and tilt (deg, left and up positive)."""
    x, y, z = (run[f"nose_truth_{a}"] for a in "xyz")
    return np.degrees(np.arctan2(-x, z)), np.degrees(np.arctan2(-y, np.hypot(x, z)))
