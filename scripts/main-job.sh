#!/usr/bin/env bash
# The main job: installs dependencies, builds (Release), optimises the obstacle-avoidance
# scenario (paper Sec. IV-A, Algorithm 1 with the paper preset) and writes its report.
# Results go to results/obstacle_avoidance/ (override the parent with WBTUNE_RESULTS); open
# report.html there. Extra arguments are passed to `wbtune optimize` (e.g. --preset default).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=${WBTUNE_RESULTS:-$root/results}
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build"
"$root/build/wbtune" optimize "$root/scenarios/obstacle_avoidance.yaml" --out "$results/obstacle_avoidance" "$@"
echo "main-job: open $results/obstacle_avoidance/report.html"
