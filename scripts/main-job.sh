#!/usr/bin/env bash
# The main job: installs dependencies, builds (Release) and runs what wbtune can do end to end.
#
# Until the scenario layer exists (optimising the obstacle-avoidance scenario and writing its
# report), the best real thing is run instead: the model and controller benchmarks, which
# simulate the iCub-like humanoid in MuJoCo under the whole-body controller and print the
# measured figures. Results go to results/ (override with WBTUNE_RESULTS).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=${WBTUNE_RESULTS:-$root/results}
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" "$root/build"
mkdir -p "$results"
wbtune="$root/build/wbtune"

echo "main-job: the obstacle-avoidance optimisation is not implemented yet;"
echo "main-job: running the simulation benchmarks of the humanoid model and controller instead."
for bench in model control; do
  if "$wbtune" bench "$bench" --help >/dev/null 2>&1; then
    echo "== wbtune bench $bench"
    "$wbtune" bench "$bench" --json | tee "$results/bench_$bench.txt"
    tail -n 1 "$results/bench_$bench.txt" > "$results/bench_$bench.json"
  fi
done
echo "main-job: figures written to $results/"
