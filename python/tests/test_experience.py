# Experience from Python (docs/experience.md): Scenario.with_context picks another instance of
# the scenario, optimize(experience=...) shares runs through a store, recommend() answers
# without running anything; a warm run on the obstacle scenario succeeds at its first trial.
import json
import pathlib

import pytest

import wbtune
from conftest import OBSTACLE, SOURCE_DIR


def records(out):
    return [json.loads(line) for line in pathlib.Path(out, "trials.jsonl").read_text().splitlines()]


def test_with_context_sets_the_declared_values_and_keeps_the_others():
    scenario = wbtune.Scenario.load(OBSTACLE)
    assert scenario.context == {"plate_height_m": 0.12, "plate_time_s": 1.0}
    assert scenario.context_ranges["plate_time_s"] == (0.4, 1.4)
    higher = scenario.with_context(plate_height_m=0.15)
    assert higher.context == {"plate_height_m": 0.15, "plate_time_s": 1.0}
    assert scenario.with_context({"plate_time_s": 0.8}).context["plate_time_s"] == 0.8
    # the plate is higher, so the nominal trial (under the plate) comes closer to its goal
    assert higher.rollout().closest_goal_error_m < scenario.rollout().closest_goal_error_m


def test_with_context_refuses_unknown_names_and_values_outside_their_range():
    scenario = wbtune.Scenario.load(OBSTACLE)
    with pytest.raises(wbtune.Error, match="'plate_mass' is not declared"):
        scenario.with_context(plate_mass=1.0)
    with pytest.raises(wbtune.Error, match=r"plate_height_m = 0\.5 is outside its range \[0\.06, 0\.18\]"):
        scenario.with_context(plate_height_m=0.5)
    strider = wbtune.Scenario.load(SOURCE_DIR / "scenarios" / "strider_reach.yaml")
    assert strider.context == {}


def test_a_run_warm_from_another_instance_succeeds_at_its_first_trial(tmp_path):
    store = tmp_path / "obstacle.sqlite"
    scenario = wbtune.Scenario.load(OBSTACLE)
    wbtune.optimize(scenario, out=tmp_path / "cold", experience=store, report=False, movie=False)
    other = scenario.with_context(plate_height_m=0.13, plate_time_s=0.95)
    advice = wbtune.recommend(other, experience=store)
    assert advice["omega_names"] == scenario.variables
    assert 0.0 < advice["success_probability"] <= 1.0
    assert other.rollout(advice["omega"]).success
    wbtune.optimize(other, out=tmp_path / "warm", experience=store, report=False, movie=False)
    warm = records(tmp_path / "warm")
    assert not warm[0]["success"] and warm[1]["success"]
    assert warm[1]["context"] == {"plate_height_m": 0.13, "plate_time_s": 0.95}
    run = json.loads((tmp_path / "warm" / "run.json").read_text())
    assert run["context"] == {"plate_height_m": 0.13, "plate_time_s": 0.95}


def test_another_scenarios_store_is_refused(tmp_path):
    store = tmp_path / "obstacle.sqlite"
    wbtune.optimize(wbtune.Scenario.load(OBSTACLE), out=tmp_path / "a", experience=store, max_trials=2, report=False, movie=False)
    push = wbtune.Scenario.load(SOURCE_DIR / "scenarios" / "push_reach.yaml")
    with pytest.raises(wbtune.Error, match="obstacle.sqlite"):
        wbtune.recommend(push, experience=store)
