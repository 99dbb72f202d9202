"""gazelab from Python: read run folders, run scenarios, and step the loop yourself.

    import gazelab
    run = gazelab.run("scenarios/uc9_pendulum.yaml", set={"duration": 5})   # a run folder, as `gazelab run` writes
    run.log                                  # log.csv as a pandas DataFrame (degrees and pixels, as in the file)
    run.metrics["tracking"]["mean"]          # metrics.json (with report=True, the default)

    s = gazelab.Session("scenarios/uc9_pendulum_watch.yaml")
    obs, info = s.reset()
    while True:
        obs, reward, terminated, truncated, info = s.step({"neck_pan": 0.1})   # rad
        if terminated or truncated:
            break
    folder = s.close()                        # the episode's run folder, complete

Bad input raises gazelab.ConfigError, whose file, line and key say where. See docs/python.md.
"""

import json
import math
import os

from ._gazelab import ConfigError
from . import _gazelab

__all__ = ["ConfigError", "Run", "load_run", "run", "Session"]


def _settings(set):
    """{"controller.kc": 0.9, ...} or ["controller.kc=0.9", ...] as the --set strings `gazelab run` takes."""
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{k}={_yaml_value(v)}" for k, v in set.items()]
    return list(set)


def _yaml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (dict, list)):
        return json.dumps(v)  # JSON is YAML
    return str(v)


def _strict_json(path):
    with open(path) as f:
        return json.load(f)


class Run:
    """A run folder, read: `log` (pandas DataFrame of log.csv: joint columns in degrees, pixel columns in pixels,
    t in seconds), `metrics`, `summary` and `head` (dicts from metrics.json, summary.json, head.json; metrics is None
    for a run without a report), `scenario` (the scenario as it ran, a dict) and `frames(camera)`."""

    def __init__(self, folder):
        self.folder = os.path.abspath(folder)
        if not os.path.isfile(os.path.join(self.folder, "summary.json")):
            raise ConfigError(f"{self.folder}: not a complete run folder (no summary.json)")
        self.summary = _strict_json(os.path.join(self.folder, "summary.json"))
        self.head = _strict_json(os.path.join(self.folder, "head.json"))
        metrics = os.path.join(self.folder, "metrics.json")
        self.metrics = _strict_json(metrics) if os.path.isfile(metrics) else None
        import yaml
        with open(os.path.join(self.folder, "scenario.yaml")) as f:
            self.scenario = yaml.safe_load(f)
        self._log = None

    @property
    def log(self):
        """log.csv as a pandas DataFrame, read on first use."""
        if self._log is None:
            import pandas
            self._log = pandas.read_csv(os.path.join(self.folder, "log.csv"), engine="c")
        return self._log

    @property
    def interrupted(self):
        return self.summary.get("note") == "interrupted"

    def frames(self, camera):
        """Yields (t, image, K, truth) for each recorded frame of camera (record.frames on): image a numpy array
        (BGR, as OpenCV reads it), K the 3x3 intrinsics, truth the target's pixel (x, y) or None."""
        import cv2
        import numpy
        folder = os.path.join(self.folder, "frames", camera)
        index = os.path.join(folder, "index.json")
        if not os.path.isfile(index):
            raise ConfigError(f"{folder}: no recorded frames (record.frames was off, or no such camera)")
        for e in _strict_json(index)["frames"]:
            image = cv2.imread(os.path.join(folder, e["image"]), cv2.IMREAD_COLOR)
            _, _, fx, fy, cx, cy = e["K"]
            K = numpy.array([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]])
            truth = e.get("truth")
            yield e["t"], image, K, (truth["x"], truth["y"]) if truth and truth["in_view"] else None

    def __repr__(self):
        return f"Run({self.folder!r})"


def load_run(folder):
    """The run folder at folder, read (see Run)."""
    return Run(folder)


def run(scenario, set=None, seed=None, rig=None, out=None, report=True):
    """Runs scenario to its end into a run folder (out, or runs/NAME-DATE-TIME), as `gazelab run` does, and reads it.
    set: settings as a dict {"key.path": value} or --set strings; seed overrides the scenario's; rig: a rig file.
    Ctrl-C ends the run early with the head at rest: the folder is complete and Run.interrupted is True."""
    folder = _gazelab.run(str(scenario), _settings(set), "" if rig is None else str(rig),
                          -1 if seed is None else int(seed), "" if out is None else str(out), bool(report))
    return Run(folder)


def _command(v):
    """A joint's action: a number (its position if it takes positions, else its rate) or (mode, number)."""
    if isinstance(v, (tuple, list)):
        mode, value = v
        return str(mode), float(value)
    return "", float(v)


def centring_reward(obs):
    """Minus how far the dominant camera's truth lies from its image centre, in pixels (the image's half diagonal
    when the target is out of view or there is no truth)."""
    cam = obs["dominant"]
    K = obs["K"][cam]
    h, w = obs["images"][cam].shape[:2]
    p = obs["truth"][cam]
    if p is None:
        return -0.5 * math.hypot(w, h)
    return -math.hypot(p[0] - K[0][2], p[1] - K[1][2])


class Session:
    """The loop stepped from Python, shaped like Gymnasium's API (without depending on it).

    reset(seed=None) -> (obs, info); step(action) -> (obs, reward, terminated, truncated, info); close() -> the
    episode's run folder. An action is a dict of joint commands in SI units: joint -> rad (rad/s for a joint that
    takes rates only), or joint -> ("velocity", rad/s) / ("position", rad) to say which; made at the last frame's time: it goes through the same processing latency and safety layer (URDF limits,
    speed limits, watchdog) as any controller's. Put `controller=none` in set to leave the head to you alone.

    obs: t (s), images (camera -> numpy array, BGR), K (camera -> 3x3), truth and targets (camera -> (x, y) pixels or
    None; truth in simulation only), joints and velocities (joint -> rad, rad/s as the drives measure them), gyro
    (rad/s or None), dominant (the dominant camera's name). reward: reward(obs) when given, else centring_reward.
    truncated: the scenario's duration is reached (or its video ended); terminated is always False.
    observation_space / action_space: plain dicts (per camera its images' shape; per joint its modes and limits).
    """

    def __init__(self, scenario, set=None, rig=None, out=None, reward=None, report=False):
        self._core = _gazelab.Session(str(scenario), _settings(set), "" if rig is None else str(rig),
                                      "" if out is None else str(out))
        self._reward = reward or centring_reward
        self._report = report
        self._spaces = None

    def reset(self, seed=None):
        self._core.reset(-1 if seed is None else int(seed), self._report)
        self._spaces = self._core.spaces()
        return self._core.observation(), {"note": self._core.note()}

    def step(self, action=None):
        self._core.step({} if action is None else {k: _command(v) for k, v in action.items()})
        obs = self._core.observation()
        truncated = not self._core.running()
        return obs, float(self._reward(obs)), False, truncated, {"note": self._core.note()}

    @property
    def observation_space(self):
        return self._need_spaces()["cameras"]

    @property
    def action_space(self):
        return self._need_spaces()["action"]

    def _need_spaces(self):
        if self._spaces is None:
            raise RuntimeError("Session: call reset() first")
        return self._spaces

    def close(self):
        """Ends the episode (the head to rest) and completes its run folder; returns it as a Run (None if none)."""
        folder = self._core.close(self._report)
        return Run(folder) if folder else None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
