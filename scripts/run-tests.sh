#!/usr/bin/env bash
# Installs dependencies, builds and runs the whole test suite with ctest, twice:
#  1. Release build in build/ (the executable is build/wbtune): every test;
#  2. AddressSanitizer + UndefinedBehaviorSanitizer build in build-sanitize/ (-O2 -g): every
#     test except the BO regret statistics (20 seeds x 30 evaluations each; they check the
#     optimiser's quality, which stage 1 does, and would take minutes under the sanitizers).
# WBTUNE_SKIP_SANITIZERS=1 runs stage 1 only.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
"$root/scripts/install-deps.sh"

"$root/scripts/build.sh" "$root/build"
(cd "$root/build" && ctest --output-on-failure -j"$jobs")

if [ "${WBTUNE_SKIP_SANITIZERS:-0}" != "1" ]; then
  "$root/scripts/build.sh" "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWBTUNE_SANITIZE=ON
  (cd "$root/build-sanitize" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     ctest --output-on-failure -j"$jobs" -E 'MedianRegret')
fi
