# Bad input from Python: an exception naming the argument (wbtune.Error, a ValueError, with the
# command line's message; TypeError for the wrong kind of object), never a crash.
import math

import numpy as np
import pytest

import wbtune
from conftest import OBSTACLE, SOURCE_DIR, run_cli


def cli_error(*args):
    code, _, err = run_cli(*args)
    assert code == 2, err
    assert err.startswith("wbtune: error: ")
    return err[len("wbtune: error: "):].strip()


def test_error_is_a_value_error():
    assert issubclass(wbtune.Error, ValueError)


def test_a_missing_scenario_file_raises_the_command_line_message(tmp_path):
    missing = tmp_path / "no_such.yaml"
    with pytest.raises(wbtune.Error) as raised:
        wbtune.Scenario.load(missing)
    assert str(raised.value) == cli_error("rollout", missing, "--out", tmp_path / "out")
    assert str(missing) in str(raised.value)


def test_a_malformed_scenario_names_file_and_line(tmp_path):
    (tmp_path / "models").symlink_to(SOURCE_DIR / "models")  # the scenario's model paths are relative
    (tmp_path / "scenarios").mkdir()
    bad = tmp_path / "scenarios" / "bad.yaml"
    bad.write_text(OBSTACLE.read_text().replace("time_limit: 10.0", "time_limit: ten"))
    with pytest.raises(wbtune.Error) as raised:
        wbtune.Scenario.load(bad)
    assert str(raised.value) == cli_error("rollout", bad, "--out", tmp_path / "out")
    assert "time_limit" in str(raised.value) and "ten" in str(raised.value)


@pytest.mark.parametrize("path", [3, None, ["a.yaml"]])
def test_load_with_a_non_path_raises_type_error_naming_path(path):
    with pytest.raises(TypeError, match="^path: "):
        wbtune.Scenario.load(path)


def test_a_wrong_length_omega_names_omega_and_the_variables(obstacle):
    with pytest.raises(wbtune.Error) as raised:
        obstacle.rollout([0.1, 0.2, 0.3])
    text = str(raised.value)
    assert text.startswith("omega: 3 values; the scenario has 2 optimisation variables (")
    for name in obstacle.variables:
        assert name in text


def test_the_wrong_length_message_matches_the_command_line(obstacle, tmp_path):
    cli = cli_error("rollout", OBSTACLE, "--omega", "0.1,0.2,0.3", "--out", tmp_path)
    with pytest.raises(wbtune.Error) as raised:
        obstacle.rollout([0.1, 0.2, 0.3])
    assert str(raised.value) == cli.replace("--omega 0.1,0.2,0.3: ", "omega: ")


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_a_non_finite_omega_names_omega_and_the_value(obstacle, bad):
    omega = obstacle.nominal_omega.copy()
    omega[1] = bad
    with pytest.raises(wbtune.Error, match="^omega: value 2 is (NaN|infinite)"):
        obstacle.rollout(omega)


def test_an_omega_outside_the_bounds_says_which_bound(obstacle):
    omega = obstacle.upper + 1.0
    with pytest.raises(wbtune.Error, match="^omega: "):
        obstacle.rollout(omega)


@pytest.mark.parametrize("bad", ["0.1,0.2", {"a": 1}, [["x", "y"]], [[0.1, 0.2]], object()])
def test_omega_of_the_wrong_type_raises_type_error_naming_omega(obstacle, bad):
    with pytest.raises(TypeError, match="^omega: "):
        obstacle.rollout(bad)


def test_optimize_checks_its_arguments_before_running(obstacle, tmp_path):
    with pytest.raises(TypeError, match="^max_trials: "):
        wbtune.optimize(obstacle, out=tmp_path, max_trials="3")
    with pytest.raises(wbtune.Error, match="^max_trials: "):
        wbtune.optimize(obstacle, out=tmp_path, max_trials=0)
    with pytest.raises(wbtune.Error, match="^optimizer: 'sgd' is not one of bo, "):
        wbtune.optimize(obstacle, out=tmp_path, optimizer="sgd")
    with pytest.raises(wbtune.Error, match="^preset: "):
        wbtune.optimize(obstacle, out=tmp_path, preset="fast")
    with pytest.raises(TypeError, match="^on_trial: "):
        wbtune.optimize(obstacle, out=tmp_path, on_trial=42)
    with pytest.raises(TypeError, match="^out: "):
        wbtune.optimize(obstacle, out=7)
    assert not (tmp_path / "trials.jsonl").exists()


def test_movie_of_a_folder_without_pose_logs_raises(tmp_path):
    with pytest.raises(wbtune.Error, match="no trial_NNNN_qpos.csv"):
        wbtune.movie(tmp_path, tmp_path / "m.mp4")
    with pytest.raises(wbtune.Error, match="does not exist"):
        wbtune.movie(tmp_path / "absent", tmp_path / "m.mp4")
