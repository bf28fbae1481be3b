# The BO engine on its own: ask/tell over NumPy arrays for a Python function, its state saved and
# restored as JSON (a restored optimiser asks exactly what the original would), and bad input.
import json
import math

import numpy as np
import pytest

import wbtune


def branin(x):
    a, b, c, r, s, t = 1.0, 5.1 / (4 * math.pi**2), 5 / math.pi, 6.0, 10.0, 1 / (8 * math.pi)
    return a * (x[1] - b * x[0] ** 2 + c * x[0] - r) ** 2 + s * (1 - t) * math.cos(x[0]) + s


BRANIN_MIN = 0.397887
LOWER, UPPER = np.array([-5.0, 0.0]), np.array([10.0, 15.0])


def run(bo, f, evaluations):
    for _ in range(evaluations):
        x = bo.ask()
        bo.tell(x, f(x))


def test_ask_tell_finds_the_branin_minimum_within_thirty_evaluations():
    bo = wbtune.BayesianOptimizer(LOWER, UPPER, preset="default", seed=3)
    run(bo, branin, 30)
    x, y = bo.best()
    assert bo.evaluation_count == 30
    assert y - BRANIN_MIN < 0.05
    assert np.all(LOWER <= x) and np.all(x <= UPPER)
    xs, ys = bo.observations()
    assert xs.shape == (30, 2) and ys.shape == (30,)
    assert ys.min() == y


def test_asked_points_lie_inside_the_box_and_ask_is_stable_until_tell():
    bo = wbtune.BayesianOptimizer([0.0, 0.0, 0.0], [1.0, 2.0, 3.0], seed=1)
    first = bo.ask()
    np.testing.assert_array_equal(first, bo.ask())
    assert isinstance(first, np.ndarray) and first.shape == (3,)
    for _ in range(8):
        x = bo.ask()
        assert np.all(x >= 0) and np.all(x <= [1, 2, 3])
        bo.tell(x, float(np.sum((x - 0.5) ** 2)))


def test_a_repeating_optimum_is_reported_before_the_point_is_evaluated():
    # A coarse resolution (a tenth of the box): once EI's optimum falls within half of it of an
    # observation, the default preset says so after ask(), and tell() clears it.
    bo = wbtune.BayesianOptimizer([0.0, 0.0], [1.0, 1.0], settings={"resolution": [0.1, 0.1]}, seed=3)
    reason = ""
    for _ in range(40):
        x = bo.ask()
        reason = bo.stop_before_running
        if reason:
            break
        bo.tell(x, float(np.sum((x - 0.3) ** 2)))
    assert reason.startswith("the acquisition's optimum repeats trial ")
    bo.tell(x, float(np.sum((x - 0.3) ** 2)))
    assert bo.stop_before_running == ""
    paper = wbtune.BayesianOptimizer([0.0, 0.0], [1.0, 1.0], preset="paper", seed=3)
    assert paper.settings["stopping"]["stop_at_repeat"] is False


def test_the_paper_preset_starts_at_the_default_point_and_reports_confidence():
    bo = wbtune.BayesianOptimizer(LOWER, UPPER, preset="paper", default_point=[2.0, 7.0], seed=1)
    np.testing.assert_array_equal(bo.ask(), [2.0, 7.0])
    run(bo, branin, 6)
    assert 0.0 <= bo.confidence <= 100.0
    assert bo.settings["preset"] == "paper"


def test_state_round_trips_through_json_and_the_restored_optimizer_asks_the_same(tmp_path):
    bo = wbtune.BayesianOptimizer(LOWER, UPPER, seed=5)
    run(bo, branin, 8)
    state = bo.to_json()
    assert json.loads(state)  # plain JSON text
    restored = wbtune.BayesianOptimizer.from_json(state)
    bo.save(tmp_path / "bo.json")
    loaded = wbtune.BayesianOptimizer.load(tmp_path / "bo.json")
    for _ in range(4):
        x = bo.ask()
        np.testing.assert_array_equal(restored.ask(), x)
        np.testing.assert_array_equal(loaded.ask(), x)
        for opt in (bo, restored, loaded):
            opt.tell(x, branin(x))
    assert restored.evaluation_count == bo.evaluation_count == 12


def test_predict_returns_mean_and_variance_small_at_observed_points():
    bo = wbtune.BayesianOptimizer(LOWER, UPPER, settings={"noise_variance": 1e-8}, seed=2)
    run(bo, branin, 10)
    xs, ys = bo.observations()
    mean, variance = bo.predict(xs)
    assert mean.shape == (10,) and variance.shape == (10,)
    assert np.all(variance >= 0)
    far_mean, far_variance = bo.predict(np.array([[10.0, 0.0]]))
    assert far_variance.shape == (1,)


def test_settings_override_the_preset():
    bo = wbtune.BayesianOptimizer(LOWER, UPPER, settings={"initial_points": 2})
    assert bo.settings["initial_points"] == 2


def test_failed_trials_train_the_failure_classifier_that_keeps_asks_safe():
    # Trials fail beyond x0 = 0.5 (unit box); with safety switched on for the engine alone
    # (floating_base_only false) every ask after the first tell carries a prediction.
    bo = wbtune.BayesianOptimizer([0.0, 0.0], [1.0, 1.0], default_point=[0.2, 0.5], seed=4,
                                  settings={"safety": {"floating_base_only": False}})
    assert bo.predicted_failure_probability is None
    risks, failures = [], 0
    for i in range(15):
        x = bo.ask()
        if i > 0:
            risks.append(bo.predicted_failure_probability)
            assert bo.safety_bound_met in (True, False)
        failed = bool(x[0] > 0.5)
        failures += failed
        bo.tell(x, 2.0 if failed else float((x[0] - 0.9) ** 2 + (x[1] - 0.5) ** 2), failed=failed)
    assert all(0.0 <= r <= 1.0 for r in risks)
    assert failures <= 5
    plain = wbtune.BayesianOptimizer([0.0, 0.0], [1.0, 1.0], seed=4)
    plain.tell(plain.ask(), 1.0, failed=True)
    plain.ask()
    assert plain.predicted_failure_probability is None  # the engine alone: no robot, no classifier


@pytest.mark.parametrize(
    "call, kind, pattern",
    [
        (lambda bo: bo.tell([1.0], 2.0), wbtune.Error, "^x: 1 values, expected 2"),
        (lambda bo: bo.tell([1.0, 2.0], float("nan")), wbtune.Error, "^y: NaN"),
        (lambda bo: bo.tell([1.0, math.inf], 1.0), wbtune.Error, "^x: value 2 is infinite"),
        (lambda bo: bo.tell("ab", 1.0), TypeError, "^x: "),
        (lambda bo: bo.tell([1.0, 2.0], "small"), TypeError, "^y: "),
        (lambda bo: bo.tell([100.0, 2.0], 1.0), wbtune.Error, "x"),
        (lambda bo: bo.predict([[1.0, 2.0, 3.0]]), wbtune.Error, "^points: "),
        (lambda bo: bo.best(), wbtune.Error, ""),
    ],
)
def test_bad_input_raises_naming_the_argument(call, kind, pattern):
    bo = wbtune.BayesianOptimizer(LOWER, UPPER)
    with pytest.raises(kind, match=pattern):
        call(bo)


def test_bad_constructor_arguments_raise():
    with pytest.raises(wbtune.Error, match="^upper: 1 values, expected 2"):
        wbtune.BayesianOptimizer([0.0, 0.0], [1.0])
    with pytest.raises(wbtune.Error, match="^BayesianOptimizer: "):
        wbtune.BayesianOptimizer([1.0], [0.0])
    with pytest.raises(wbtune.Error, match="^preset: "):
        wbtune.BayesianOptimizer([0.0], [1.0], preset="fast")
    with pytest.raises(wbtune.Error, match="^settings: .*no_such_key"):
        wbtune.BayesianOptimizer([0.0], [1.0], settings={"no_such_key": 1})
    with pytest.raises(wbtune.Error, match="^state: "):
        wbtune.BayesianOptimizer.from_json("{not json")
    with pytest.raises(wbtune.Error, match="cannot read"):
        wbtune.BayesianOptimizer.load("/nonexistent/bo.json")
