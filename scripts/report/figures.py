"""The figures of a run: the leaves of its metrics.json (report.py writes it), addressed by dotted path.

    flatten(metrics)       {"tracking.precision_5px": 0.84, "saccades.count": 3, ...}
    figure(metrics, path)  one of those values; KeyError when the run does not provide it

Nested objects join their keys with '.'; a list becomes <key>.count, its length; numbers (NaN included), booleans,
strings and None stay as they are. The top-level `run` and `scenario` name the run and `incomplete` says what a
stopped run left out: they are no figures, and neither
is anything that measures the machine rather than the simulated behaviour (WALL_CLOCK): a sweep's figures must not
depend on where its points ran.
"""

import math
import os

import yaml

# The names of the run itself, at the top level only (a nested "scenario" is a figure like any other).
RUN_NAMES = ("run", "scenario", "incomplete")

# Figures measured in wall-clock time, not in simulated time: a key (at any depth) ending in one of these is dropped
# with everything under it. real_time_factor also matches loop_real_time_factor; *ms_per_frame is the replay's speed;
# *_wall_s are wall-clock seconds (set-up, loop stages).
WALL_CLOCK = ("real_time_factor", "ms_per_frame", "_wall_s")


def wall_clock(key):
    """Whether a metrics key measures wall-clock time (see WALL_CLOCK)."""
    return str(key).endswith(WALL_CLOCK)


def strict(value):
    """The value with every NaN or infinity replaced by None: strict JSON (null for a figure that does not exist).
    NumPy scalars (shape ()) become Python numbers."""
    if getattr(value, "shape", None) == ():
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: strict(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [strict(v) for v in value]
    return value


def flatten(metrics):
    """The figures of one run's metrics (a dict, as json.load gives it): dotted path -> number, bool, str or None."""
    if not isinstance(metrics, dict):
        raise TypeError(f"metrics must be a JSON object, not {type(metrics).__name__}")
    out = {}

    def walk(prefix, node):
        for key, value in node.items():
            if wall_clock(key):
                continue
            path = f"{prefix}{key}"
            if isinstance(value, dict):
                walk(path + ".", value)
            elif isinstance(value, list):
                out[path + ".count"] = len(value)
            else:
                out[path] = value

    walk("", {k: v for k, v in metrics.items() if k not in RUN_NAMES})
    return out


def figure(metrics, path):
    """The figure at a dotted path, by flatten's rules ('saccades.count': the number of saccades). A path the run
    lacks, a path to a block rather than a leaf, and a dropped figure (RUN_NAMES, WALL_CLOCK) raise KeyError."""
    figures = flatten(metrics)
    if path not in figures:
        raise KeyError(path)
    return figures[path]


CATALOGUE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "figures.yaml")


def catalogue(cameras, path=CATALOGUE):
    """Every figure figures.yaml lists, its placeholders expanded (<camera>: the given log prefixes)."""
    with open(path) as f:
        data = yaml.safe_load(f)
    places = {f"<{k}>": [str(v) for v in vs] for k, vs in (data.get("placeholders") or {}).items()}
    places["<camera>"] = list(cameras)
    out = set()
    for pattern in data["figures"]:
        done = [pattern]
        for word, values in places.items():
            done = [d.replace(word, v, 1) for d in done for v in values] if any(word in d for d in done) else done
        out.update(done)
    return out


def uncatalogued(metrics, cameras, path=CATALOGUE):
    """The figures of a run (strings aside: labels, not figures) that figures.yaml does not list."""
    known = catalogue(cameras, path)
    return sorted(k for k, v in flatten(metrics).items() if not isinstance(v, str) and k not in known)
