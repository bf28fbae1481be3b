# wbtune.optimize writes what `wbtune optimize` writes (same files, same trials for the same
# seed), calls on_trial with each trial's record, and lets an exception raised there propagate.
import json
import os

import pytest

import wbtune
from conftest import OBSTACLE, run_cli

TIMING_KEYS = {"rollout_wall_s", "bo_update_s"}


def trial_records(dir):
    return [json.loads(line) for line in (dir / "trials.jsonl").read_text().splitlines()]


def without_timings(record):
    return {k: v for k, v in record.items() if k not in TIMING_KEYS}


def listing(dir):
    return sorted(str(p.relative_to(dir)) for p in dir.rglob("*") if p.is_file())


@pytest.fixture(scope="module")
def python_run(obstacle, tmp_path_factory):
    out = tmp_path_factory.mktemp("python_run")
    seen = []
    summary = wbtune.optimize(obstacle, out=out, max_trials=2, seed=4, on_trial=seen.append)
    return out, summary, seen


@pytest.fixture(scope="module")
def cli_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli_run")
    code, stdout, stderr = run_cli("optimize", OBSTACLE, "--out", out, "--max-trials", 2, "--seed", 4)
    assert code == 0, stderr
    return out


def test_optimize_writes_the_same_files_as_the_command_line(python_run, cli_run):
    out, _, _ = python_run
    assert listing(out) == listing(cli_run)
    for name in ("trials.jsonl", "summary.json", "run.json", "report.html", "nominal_vs_optimised.mp4", "trial_0000_qpos.csv"):
        assert (out / name).is_file(), name


def test_optimize_runs_the_same_trials_as_the_command_line(python_run, cli_run):
    out, summary, _ = python_run
    assert [without_timings(r) for r in trial_records(out)] == [without_timings(r) for r in trial_records(cli_run)]
    cli_summary = json.loads((cli_run / "summary.json").read_text())
    for key in ("optimizer", "seed", "nominal", "optimized", "recommended", "trials", "stop_reason", "omega_names", "bounds"):
        assert summary[key] == cli_summary[key], key
    assert summary == json.loads((out / "summary.json").read_text())


def test_the_result_is_the_best_observed_trial_beside_the_recommendation(python_run):
    # Issue 13 item 6b: "optimized" is the best trial (a success first, then the lowest cost, then
    # the earlier), whatever the run ended on; "recommended" is the optimiser's own choice.
    out, summary, _ = python_run
    records = trial_records(out)
    best = min(records, key=lambda r: (not r["success"], r["cost"]["objective"], r["trial"]))
    assert summary["optimized"]["trial"] == best["trial"]
    assert summary["optimized"]["success"] == best["success"]
    recommended = summary["recommended"]
    assert recommended is not None
    assert recommended["cost"] == records[recommended["trial"]]["cost"]["objective"]


def test_on_trial_sees_every_trial_record_in_order(python_run):
    out, _, seen = python_run
    assert seen == trial_records(out)
    assert [r["trial"] for r in seen] == list(range(len(seen)))


def test_the_report_embeds_the_movie(python_run):
    out, _, _ = python_run
    html = (out / "report.html").read_text()
    assert '<video controls preload=metadata src="nominal_vs_optimised.mp4">' in html
    assert os.path.getsize(out / "nominal_vs_optimised.mp4") > 10_000


class Stop(Exception):
    pass


def test_an_exception_raised_in_on_trial_propagates_and_stops_the_run(obstacle, tmp_path):
    calls = []

    def on_trial(record):
        calls.append(record["trial"])
        raise Stop("enough after trial %d" % record["trial"])

    with pytest.raises(Stop, match="enough after trial 0"):
        wbtune.optimize(obstacle, out=tmp_path, max_trials=3, on_trial=on_trial)
    assert calls == [0]
    assert len(trial_records(tmp_path)) == 1  # the trial was logged before on_trial ran
    assert not (tmp_path / "summary.json").exists()
    # The module is still usable afterwards.
    assert wbtune.Scenario.load(OBSTACLE).variables == obstacle.variables


def test_without_movie_and_report_only_the_run_files_are_written(obstacle, tmp_path):
    summary = wbtune.optimize(obstacle, out=tmp_path, optimizer="random", max_trials=1, seed=2, movie=False, report=False)
    assert summary["optimizer"] == "random"
    names = set(listing(tmp_path))
    assert "nominal_vs_optimised.mp4" not in names and "report.html" not in names
    assert {"trials.jsonl", "summary.json", "run.json", "trial_0000.csv", "trial_0000_qpos.csv"} <= names


def test_parallel_runs_trials_in_workers_and_matches_the_command_line(obstacle, tmp_path):
    # Random search proposes the same points in batches as one at a time: the same trials, with
    # their batch; the command line's --parallel 2 gives the same log.
    out = tmp_path / "python"
    summary = wbtune.optimize(obstacle, out=out, optimizer="random", max_trials=3, seed=2, parallel=2, movie=False,
                              report=False)
    assert summary["parallel"]["width"] == 2 and summary["parallel"]["workers"] == "processes"
    records = trial_records(out)
    assert [r["batch"] for r in records] == [0, 0, 1, 1]
    cli = tmp_path / "cli"
    code, _, stderr = run_cli("optimize", OBSTACLE, "--out", cli, "--optimizer", "random", "--max-trials", 3, "--seed", 2,
                              "--parallel", 2, "--no-report", "--no-movie")
    assert code == 0, stderr
    assert [without_timings(r) for r in records] == [without_timings(r) for r in trial_records(cli)]
    with pytest.raises(wbtune.Error, match="parallel: expected a whole number >= 1, got 0"):
        wbtune.optimize(obstacle, out=tmp_path / "bad", parallel=0)
