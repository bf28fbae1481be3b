#!/usr/bin/env bash
# The main job: installs dependencies, builds (Release) only the wbtune executable (no tests,
# no Python module: it runs neither; scripts/run-tests.sh builds and runs them), optimises the
# obstacle-avoidance scenario (paper Sec. IV-A, Algorithm 1 with the paper preset) and writes
# its movie (nominal_vs_optimised.mp4) and report.
# Results go to results/obstacle_avoidance/ (override the parent with WBTUNE_RESULTS); open
# report.html there. Extra arguments are passed to `wbtune optimize` (e.g. --preset default).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=${WBTUNE_RESULTS:-$root/results}
"$root/scripts/install-deps.sh"
echo "main-job: building only the wbtune executable (tests and Python module off; scripts/run-tests.sh builds those)"
WBTUNE_BUILD_TARGETS=wbtune "$root/scripts/build.sh" "$root/build" -DWBTUNE_BUILD_TESTS=OFF -DWBTUNE_PYTHON=OFF
"$root/build/wbtune" optimize "$root/scenarios/obstacle_avoidance.yaml" --out "$results/obstacle_avoidance" "$@"
echo "main-job: open $results/obstacle_avoidance/report.html"
