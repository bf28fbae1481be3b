# Trials run by a Python function instead of wbtune's own rollout (optimize's run_trial): with
# wbtune's rollout as the function (Scenario.play_trial), the same trials as in process; a
# refused log is asked for again; a function that returns no log or raises ends the run.
import json
import pathlib

import numpy as np
import pytest

import wbtune
from conftest import OBSTACLE, SOURCE_DIR

HEAVY = SOURCE_DIR / "scenarios" / "heavy_weight.yaml"


def records(out):
    return [json.loads(line) for line in pathlib.Path(out, "trials.jsonl").read_text().splitlines()]


def optimise(scenario, out, max_trials=3, **kwargs):
    return wbtune.optimize(scenario, out=out, max_trials=max_trials, report=False, movie=False, **kwargs)


@pytest.mark.parametrize("scenario_file", [OBSTACLE, HEAVY], ids=["obstacle", "heavy_weight"])
def test_wbtunes_own_rollout_as_run_trial_gives_the_in_process_trials(scenario_file, tmp_path):
    scenario = wbtune.Scenario.load(scenario_file)
    optimise(scenario, tmp_path / "in_process")
    optimise(scenario, tmp_path / "function", run_trial=scenario.play_trial)
    a, b = records(tmp_path / "in_process"), records(tmp_path / "function")
    assert len(a) == len(b) == 4
    for x, y in zip(a, b):
        assert np.allclose(x["omega"], y["omega"], rtol=0, atol=1e-9)
        assert abs(x["cost"]["objective"] - y["cost"]["objective"]) <= 1e-9
        assert x["success"] == y["success"] and x["fell"] == y["fell"]
    assert (tmp_path / "function" / "trial_0001_reference.json").exists()
    assert (tmp_path / "function" / "trial_0001_executed.csv").exists()
    assert (tmp_path / "function" / "trial_0001_qpos.csv").exists()


def test_run_trial_is_given_the_reference_and_its_samples(obstacle, tmp_path):
    seen = []

    def run_trial(reference):
        seen.append(reference)
        return obstacle.play_trial(reference)

    optimise(obstacle, tmp_path, run_trial=run_trial, max_trials=1)
    reference = seen[0]
    assert reference["format"] == "wbtune-trial-reference" and reference["trial"] == 0
    assert reference["omega"]["values"] == pytest.approx(list(obstacle.nominal_omega))
    samples = reference["samples"]
    task = reference["tasks"][0]["name"]
    assert len(samples["t"]) == len(samples[task + "_x"]) == round(reference["time_limit"] / reference["control_period"]) + 1
    assert samples["t"][0] == 0.0
    # At t = 0 the reference is the task's origin; at the end its goal.
    assert np.allclose([samples[task + "_" + a][0] for a in "xyz"], reference["tasks"][0]["origin"])
    assert np.allclose([samples[task + "_" + a][-1] for a in "xyz"], reference["tasks"][0]["goal"])
    assert "t" in reference["log"]["required_columns"]


def test_a_refused_log_is_asked_for_again(obstacle, tmp_path):
    calls = []

    def run_trial(reference):
        calls.append(reference["trial"])
        log = obstacle.play_trial(reference)
        if len(calls) == 1:
            del log[next(column for column in log if column.startswith("tau_"))]  # a torque missing: refused
        elif len(calls) == 2:
            log["act_x"] = log["act_x"][:-1]  # one value short: refused too
        return log

    optimise(obstacle, tmp_path, run_trial=run_trial, max_trials=1)
    assert calls[:3] == [0, 0, 0]
    assert "act_x" in (tmp_path / "trial_0000_executed.refused-1.csv").read_text()
    assert len(records(tmp_path)) == 2


def test_a_log_refused_every_time_ends_the_run_naming_why(obstacle, tmp_path):
    def run_trial(reference):
        log = obstacle.play_trial(reference)
        log["act_y"][5] = float("nan")
        return log

    with pytest.raises(wbtune.Error, match=r"trial 0: the log was refused 2 times; the last time: the log run_trial returned "
                                           r"for trial 0: line 8, column 'act_y': 'nan' is not finite"):
        optimise(obstacle, tmp_path, run_trial=run_trial, trial_attempts=2)


def test_a_run_trial_that_returns_no_log_or_raises_ends_the_run(obstacle, tmp_path):
    with pytest.raises(TypeError, match="run_trial's answer for trial 0: expected a dict"):
        optimise(obstacle, tmp_path / "none", run_trial=lambda reference: None)

    def broken(reference):
        raise RuntimeError("the robot's emergency stop is pressed")

    with pytest.raises(RuntimeError, match="emergency stop"):
        optimise(obstacle, tmp_path / "raises", run_trial=broken)
    with pytest.raises(TypeError, match="run_trial: expected a callable"):
        optimise(obstacle, tmp_path / "not_callable", run_trial=3)
