#!/usr/bin/env bash
# Fuzzes the scenario loader for 60 s and the reading of a trial program's log for 30 s with
# libFuzzer under ASan + UBSan (tests/fuzz).
# Builds only what the fuzzer needs, with clang, in build-fuzz/ (or $1), then runs the
# ctest tests labelled "fuzz": write the seeds (shipped scenarios + the bad-scenario corpus),
# fuzz. A finding leaves build-fuzz/tests/fuzz/crash-* (or leak-*, timeout-*); replay it with
#   build-fuzz/tests/fuzz/fuzz_scenario_loader build-fuzz/tests/fuzz/crash-...
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$root/build-fuzz}
command -v clang++ >/dev/null || { echo "run-fuzz: clang++ not found (scripts/install-deps.sh installs clang)" >&2; exit 1; }

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
CC=clang CXX=clang++ cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWBTUNE_SANITIZE=ON -DWBTUNE_FUZZ=ON \
  -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link "${launcher[@]}" >/dev/null
cmake --build "$dir" -j"$(nproc)" --target fuzz_scenario_loader write_scenario_seeds fuzz_executed_log write_log_seeds
(cd "$dir" && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
   ctest --output-on-failure -L fuzz)
