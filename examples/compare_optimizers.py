#!/usr/bin/env python3
"""Runs one scenario with two optimisers and compares their best cost against the trial count.

Usage (from the repository, after the normal build):
    PYTHONPATH=build/python /usr/bin/python3 examples/compare_optimizers.py \
        [--scenario scenarios/obstacle_avoidance.yaml] [--optimizers bo-paper,random] \
        [--max-trials 8] [--seed 1] [--out results/compare_optimizers]

Each optimiser's run goes to OUT/<optimizer>/ (the files of `wbtune optimize`, without movie and
report); the best cost after each trial is printed as a table and, when matplotlib can be
imported, plotted to OUT/best_cost.png (otherwise the script says it skipped the plot).
"""
import argparse
import math
import pathlib
import sys

import wbtune

ROOT = pathlib.Path(__file__).resolve().parents[1]


def best_so_far(costs):
    best, out = math.inf, []
    for c in costs:
        best = min(best, c)
        out.append(best)
    return out


def run(scenario, optimizer, args):
    costs = []

    def on_trial(record):
        costs.append(record["cost"]["objective"])
        status = "success" if record["success"] else (record["failure"] or "goal not reached")
        print(f"  {optimizer:>10} trial {record['trial']:2d}  cost {costs[-1]:8.4f}  {status}", flush=True)

    summary = wbtune.optimize(scenario, out=args.out / optimizer, optimizer=optimizer, max_trials=args.max_trials,
                              seed=args.seed, on_trial=on_trial, movie=False, report=False)
    return costs, summary


def plot(curves, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("compare_optimizers: matplotlib is not installed: plot skipped (apt-get install python3-matplotlib)")
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, best in curves.items():
        ax.step(range(len(best)), best, where="post", marker="o", label=name)
    ax.set_xlabel("trial (0 = nominal)")
    ax.set_ylabel("best normalised cost so far")
    ax.set_yscale("log")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"compare_optimizers: plot {path}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", type=pathlib.Path, default=ROOT / "scenarios" / "obstacle_avoidance.yaml")
    parser.add_argument("--optimizers", default="bo-paper,random", help="two optimiser kinds, comma separated")
    parser.add_argument("--max-trials", type=int, default=8)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", type=pathlib.Path, default=ROOT / "results" / "compare_optimizers")
    args = parser.parse_args()
    optimizers = [o.strip() for o in args.optimizers.split(",") if o.strip()]
    if len(optimizers) != 2:
        parser.error(f"--optimizers: expected two optimiser kinds, got {args.optimizers!r}")

    try:
        scenario = wbtune.Scenario.load(args.scenario)
    except wbtune.Error as e:
        sys.exit(f"compare_optimizers: {e}")
    print(f"compare_optimizers: {scenario.name}, omega = {', '.join(scenario.variables)}, "
          f"nominal {scenario.nominal_omega}, up to {args.max_trials} trials each")
    curves, summaries = {}, {}
    for optimizer in optimizers:
        costs, summaries[optimizer] = run(scenario, optimizer, args)
        curves[optimizer] = best_so_far(costs)

    print("\nbest cost after each trial")
    print("trial " + "".join(f"{o:>12}" for o in optimizers))
    for i in range(max(len(c) for c in curves.values())):
        print(f"{i:5d} " + "".join(f"{c[i]:12.4f}" if i < len(c) else f"{'':>12}" for c in curves.values()))
    for optimizer, s in summaries.items():
        print(f"{optimizer}: {s['trials']} trials, optimised trial {s['optimized']['trial']} "
              f"{'succeeded' if s['optimized']['success'] else 'failed'} (goal error {s['optimized']['goal_error_m']:.3f} m), "
              f"trials to success {s['trials_to_success']}; {s['stop_reason']}")
    plot(curves, args.out / "best_cost.png")


if __name__ == "__main__":
    main()
