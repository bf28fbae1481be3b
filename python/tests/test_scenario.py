# Scenario.load and Scenario.rollout: the scenario's variables, bounds and nominal omega, and one
# trial's cost, outcome and time series, checked against the command line's own rollout.
import json
import threading
import time

import numpy as np

import wbtune
from conftest import OBSTACLE, run_cli


def test_load_gives_variables_bounds_and_a_nominal_omega_inside_them(obstacle):
    assert obstacle.name
    assert obstacle.file == str(OBSTACLE)
    assert len(obstacle.variables) == 2 and len(obstacle.units) == 2
    lower, upper = obstacle.bounds
    assert isinstance(lower, np.ndarray) and lower.shape == (2,) and upper.shape == (2,)
    assert np.all(lower < upper)
    assert np.all(lower <= obstacle.nominal_omega) and np.all(obstacle.nominal_omega <= upper)
    np.testing.assert_array_equal(obstacle.lower, lower)


def test_load_accepts_a_pathlike_and_a_str(obstacle):
    again = wbtune.Scenario.load(str(OBSTACLE))
    np.testing.assert_array_equal(again.nominal_omega, obstacle.nominal_omega)


def test_rollout_series_have_one_row_per_control_step_and_end_at_the_reported_goal_error(nominal_rollout):
    r = nominal_rollout
    series = r.trajectories
    n = series["t"].shape[0]
    assert n > 10
    assert np.all(np.diff(series["t"]) > 0)
    assert series["reference"].shape == (n, 3) and series["actual"].shape == (n, 3)
    assert series["goal_error"].shape == (n,)
    assert series["torques"].shape == (n, len(series["torque_names"])) and len(series["torque_names"]) > 0
    assert series["task_errors"].shape == (n, len(series["task_names"]))
    assert "right_hand" in series["task_names"]
    # The last logged goal error is the trial's final goal error, and the actual hand position's
    # distance to the goal is that error.
    assert abs(series["goal_error"][-1] - r.goal_error_m) < 1e-6
    assert abs(np.linalg.norm(series["actual"][-1] - r.goal) - r.goal_error_m) < 1e-6
    assert r.sim_s >= series["t"][-1] - 1e-9


def test_rollout_cost_and_components_are_those_of_the_command_line_rollout(nominal_rollout, tmp_path):
    code, out, err = run_cli("rollout", OBSTACLE, "--out", tmp_path)
    assert code == 0, err
    record = json.loads((tmp_path / "trials.jsonl").read_text().splitlines()[0])
    assert nominal_rollout.cost == record["cost"]["j_T"]
    assert nominal_rollout.costs == record["cost"]
    assert nominal_rollout.success == record["success"]
    assert nominal_rollout.failure == record["failure"]
    np.testing.assert_array_equal(nominal_rollout.omega, record["omega"])


def test_the_nominal_obstacle_trial_fails_and_a_higher_waypoint_raises_the_reference(obstacle, nominal_rollout):
    # The plate blocks the straight path (scenarios/obstacle_avoidance.yaml): the nominal trial
    # does not reach the goal. Omega's first variable is the mid waypoint's height: at the top of
    # its range the hand's reference climbs higher.
    assert nominal_rollout.success is False
    assert obstacle.variables[0].startswith("z")
    omega = obstacle.nominal_omega.copy()
    omega[0] = obstacle.upper[0]
    high = obstacle.rollout(omega)
    assert high.out is None
    assert high.trajectories["reference"][:, 2].max() > nominal_rollout.trajectories["reference"][:, 2].max() + 0.01
    assert high.cost != nominal_rollout.cost


def test_rollout_releases_the_gil(obstacle):
    ticks = 0
    done = threading.Event()

    def count():
        nonlocal ticks
        while not done.is_set():
            ticks += 1
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    try:
        start = ticks
        obstacle.rollout()
        during = ticks - start
    finally:
        done.set()
        thread.join()
    # A rollout of several seconds: the other thread ran throughout, not just before and after.
    assert during > 100
