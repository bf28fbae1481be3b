#!/usr/bin/env bash
# Installs dependencies, builds and runs the whole test suite with ctest, in three stages:
#  1. Release build in build/ (the executable is build/wbtune, the Python module build/python/):
#     every test, the Python module's pytest files included (ctest entries python_test_*);
#  2. AddressSanitizer + UndefinedBehaviorSanitizer build in build-sanitize/ (-O2 -g, MPI off): every
#     test except the BO regret statistics (20 seeds x 30 evaluations each; they check the
#     optimiser's quality, which stage 1 does, and would take minutes under the sanitizers);
#  3. the scenario loader fuzzed for 60 s and the reading of a trial log for 30 s by libFuzzer
#     (clang, ASan + UBSan) in build-fuzz/
#     (scripts/run-fuzz.sh);
#  4. the results-folder and command-line tests from a clone of HEAD directly below $HOME, in a
#     folder whose name has a space and a non-ASCII letter, built through a symbolic link
#     (scripts/check-clone-paths.sh; issue 34): stage 1's ccache serves all but the few files
#     that embed the checkout's path.
# WBTUNE_SKIP_SANITIZERS=1 skips stage 2, WBTUNE_SKIP_FUZZ=1 stage 3, WBTUNE_SKIP_CLONE_PATHS=1 stage 4.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc)
"$root/scripts/install-deps.sh"

# Tests and the Python module on explicitly: scripts/main-job.sh configures the same build/ without them.
"$root/scripts/build.sh" "$root/build" -DWBTUNE_BUILD_TESTS=ON -DWBTUNE_PYTHON=ON
(cd "$root/build" && ctest --output-on-failure -j"$jobs")

if [ "${WBTUNE_SKIP_SANITIZERS:-0}" != "1" ]; then
  # MPI off here: Open MPI's own start-up allocations are never freed (LeakSanitizer reports
  # about 40 of them at MPI_Finalize, many from dlopen'ed components that a suppression cannot
  # name), so the sanitizer stage tests the build without MPI; stage 1 runs the MPI tests.
  "$root/scripts/build.sh" "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWBTUNE_SANITIZE=ON -DWBTUNE_BUILD_TESTS=ON \
    -DWBTUNE_MPI=OFF
  (cd "$root/build-sanitize" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     ctest --output-on-failure -j"$jobs" -E 'MedianRegret')
fi

if [ "${WBTUNE_SKIP_FUZZ:-0}" != "1" ]; then
  "$root/scripts/run-fuzz.sh" "$root/build-fuzz"
fi

if [ "${WBTUNE_SKIP_CLONE_PATHS:-0}" != "1" ]; then
  "$root/scripts/check-clone-paths.sh"
fi
