"""The Python module (python/gazelab): a run folder read into pandas and dicts, a scenario run from Python, and the
loop stepped from Python with actions that go through the same latency line and safety layer as a controller's.
ctest runs this with PYTHONPATH=BUILD/python (pytest, Debian's python3-pytest)."""

import csv
import math
import os

import pytest

import gazelab

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PANTILT = os.path.join(ROOT, "scenarios", "pantilt_step.yaml")


def test_run_writes_the_folder_the_cli_writes_and_load_run_reads_it(tmp_path):
    run = gazelab.run(os.path.join(ROOT, "scenarios", "uc9_pendulum_watch.yaml"), set={"duration": 2},
                      out=tmp_path / "run")
    assert run.summary["frames"] == 60 and run.summary["scenario"] == "uc9_pendulum_watch"
    assert run.metrics["tracking"]["frames"] == 60  # the report ran: metrics.json
    assert run.scenario["duration"] == 2 and run.head["name"] == "uc9"
    with open(tmp_path / "run" / "log.csv") as f:
        rows = list(csv.reader(f))
    log = run.log
    assert list(log.columns) == rows[0]
    assert len(log) == len(rows) - 1 == 60
    # The same numbers as the file says, column by column (nan where the file has none).
    for name in ("t", "neck_pan_pos", "left_truth_x"):
        k = rows[0].index(name)
        for value, row in zip(log[name], rows[1:]):
            assert (math.isnan(value) and row[k] in ("", "nan")) or value == pytest.approx(float(row[k]), abs=0)
    assert log["t"].is_monotonic_increasing


def test_bad_input_raises_config_error_with_file_line_and_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    with open(PANTILT) as f:
        text = f.read()
    bad.write_text(text.replace("duration: 2\n", "duration: 2\ndurations: 3\n"))
    line = text[: text.index("duration: 2\n")].count("\n") + 2
    with pytest.raises(gazelab.ConfigError) as e:
        gazelab.run(bad, out=tmp_path / "never")
    assert e.value.file == str(bad) and e.value.line == line and e.value.key == "durations"
    assert not (tmp_path / "never").exists()


def centre_with_the_pan(session, gain):
    """A proportional law on the tracker's target, written in Python: the pan turns toward it (a target right of the
    centre turns the camera right: negative pan). gain 0: no action at all. Returns the last x error (px)."""
    obs, _ = session.reset()
    error = None
    while True:
        x = obs["targets"]["cam"]
        K = obs["K"]["cam"]
        error = x[0] - K[0][2]
        action = {"pan": obs["joints"]["pan"] - gain * math.atan(error / K[0][0])} if gain else None
        obs, reward, terminated, truncated, info = session.step(action)
        assert not terminated
        if truncated:
            return x[0] - K[0][2]


def test_a_python_law_stepped_through_the_session_centres_the_step(tmp_path):
    with gazelab.Session(PANTILT, set={"controller": "none"}, out=tmp_path / "episode") as s:
        assert abs(centre_with_the_pan(s, 0.5)) <= 3.0
        space = s.action_space
        assert space["pan"]["modes"] == ["position"] and space["pan"]["low"] < 0 < space["pan"]["high"]
        assert s.observation_space["cam"] == (240, 320, 3)
    run = gazelab.load_run(tmp_path / "episode")  # the episode's run folder, complete
    assert len(run.log) == 60 and run.summary["frames"] == 60
    assert abs(run.log["pan_pos"].iloc[-1]) > 10  # deg: it turned about atan(60 / 257.3 px) = 13 deg


def test_twin_without_actions_the_step_stays_off_centre(tmp_path):
    with gazelab.Session(PANTILT, set={"controller": "none"}, out=tmp_path / "episode") as s:
        assert abs(centre_with_the_pan(s, 0.0)) > 50.0


def test_images_rewards_and_truth_come_with_every_step(tmp_path):
    with gazelab.Session(PANTILT, set={"controller": "none", "duration": 0.2}, out=tmp_path / "e") as s:
        obs, info = s.reset()
        image = obs["images"]["cam"]
        assert image.shape == (240, 320, 3) and image.dtype.name == "uint8" and image.std() > 1.0
        assert obs["truth"]["cam"][0] == pytest.approx(obs["K"]["cam"][0][2] + 60, abs=1.0)
        _, reward, _, _, _ = s.step()
        assert reward == pytest.approx(-math.hypot(60, 40), abs=1.5)  # minus the truth's distance from the centre


def test_an_action_past_the_joints_limit_is_clamped_by_the_safety_layer(tmp_path):
    with gazelab.Session(PANTILT, set={"controller": "none", "duration": 1.5}, out=tmp_path / "e") as s:
        s.reset()
        high = s.action_space["pan"]["high"]
        truncated = False
        while not truncated:
            obs, _, _, truncated, _ = s.step({"pan": 10.0})  # rad: far past the URDF's limit
        assert obs["joints"]["pan"] == pytest.approx(high, abs=0.01)


def test_an_action_for_a_joint_the_head_lacks_is_refused_by_name(tmp_path):
    with gazelab.Session(PANTILT, set={"controller": "none", "duration": 0.2}, out=tmp_path / "e") as s:
        s.reset()
        with pytest.raises(gazelab.ConfigError) as e:
            s.step({"neck_pan": 0.1})
        assert e.value.key == "neck_pan" and "pan, tilt" in str(e.value)
        with pytest.raises(gazelab.ConfigError, match="takes no velocity"):
            s.step({"pan": ("velocity", 0.1)})  # the pan-tilt's servos take positions only


def test_a_session_refuses_steps_before_reset_and_after_its_end(tmp_path):
    s = gazelab.Session(PANTILT, set={"controller": "none", "duration": 0.2}, out=tmp_path / "e")
    with pytest.raises(RuntimeError, match="reset"):
        s.step()
    with pytest.raises(RuntimeError, match="reset"):
        s.action_space
    s.reset()
    truncated = False
    while not truncated:
        _, _, _, truncated, _ = s.step()
    with pytest.raises(RuntimeError, match="episode is over"):
        s.step()
    # A second episode: its own run folder beside the first.
    s.reset(seed=2)
    first, second = gazelab.load_run(tmp_path / "e"), s.close()
    assert second.folder == str(tmp_path / "e-2") and second.summary["seed"] == 2 and first.summary["seed"] == 1
    assert s.close() is None  # nothing left to close


def test_a_drive_that_takes_rates_is_stepped_in_rad_per_s(tmp_path):
    babybot = os.path.join(ROOT, "scenarios", "babybot_track.yaml")
    with gazelab.Session(babybot, set={"controller": "none", "duration": 1.0}, out=tmp_path / "e") as s:
        obs, _ = s.reset()
        assert "velocity" in s.action_space["neck_pan"]["modes"]
        start = obs["joints"]["neck_pan"]
        truncated = False
        while not truncated:
            obs, _, _, truncated, _ = s.step({"neck_pan": ("velocity", 0.2)})  # rad/s
        assert obs["joints"]["neck_pan"] - start == pytest.approx(0.2 * obs["t"], abs=0.03)
        assert obs["gyro"] is not None and len(obs["gyro"]) == 3


def test_without_out_a_run_goes_to_runs_name_date_time(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    run = gazelab.run(PANTILT, set=["duration=0.2"], report=False)
    assert os.path.dirname(run.folder) == str(tmp_path / "runs")
    assert os.path.basename(run.folder).startswith("pantilt_step-") and run.metrics is None
