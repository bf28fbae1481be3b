#!/usr/bin/env bash
# Issue 34: runs the results-folder and command-line tests from a clone of this checkout's HEAD
# at a place unlike the developer's: directly below $HOME (so --out of its parent is the home
# folder as well as an ancestor of the checkout), in a folder whose name has a space and a
# non-ASCII letter, configured and built through a symbolic link to it. One clone has all three,
# so the stage builds once.
# Usage: scripts/check-clone-paths.sh [CLONE_DIR...]
#   Without arguments, the clone above (made with mktemp, never an existing folder); with
#   arguments, one clone at each CLONE_DIR (which must not exist yet), built at its own path.
# Each clone builds only wbtune, test_cli and test_optim, with the options of run-tests.sh's
# stage 1, so ccache serves every file but those that embed the checkout's path (see
# wbtune_source_dir_for in cmake/wbtune.cmake). Uncommitted changes are not in the clones.
# The clones are removed at the end, also when a step fails. Prints each clone's time and its
# own ccache results (from ccache's stats log, so other builds on the machine do not count).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
filter_optim='ResultsFolder.*'
filter_cli='*BadCommandLine*:GoodCommandLine.*'
made=()
cleanup() { for dir in "${made[@]}"; do rm -rf -- "$dir"; done; }
trap cleanup EXIT

# The results of the compilations a ccache stats log recorded (a direct hit skips the preprocessor).
ccache_results() {
  awk '{ n[$1]++ } END { printf "ccache: %d direct hits, %d preprocessed hits, %d misses",
                         n["direct_cache_hit"], n["preprocessed_cache_hit"], n["cache_miss"] }' "$1"
}

# check CLONE_DIR [BUILD_VIA]: clones HEAD into CLONE_DIR, builds it through BUILD_VIA (the
# clone's path or a link to it), runs the tests there.
check() {
  local clone=$1 via=${2:-$1} start log stats
  start=$(date +%s)
  log=$(mktemp) stats=$(mktemp)
  made+=("$log" "$stats")
  git clone --quiet --no-checkout "$root" "$clone"
  git -C "$clone" fetch --quiet "$root" HEAD  # HEAD even when detached or on no branch
  git -C "$clone" checkout --quiet --detach FETCH_HEAD
  CCACHE_STATSLOG=$stats WBTUNE_BUILD_TARGETS="wbtune test_cli test_optim" \
    "$via/scripts/build.sh" "$via/build" -DWBTUNE_BUILD_TESTS=ON -DWBTUNE_PYTHON=ON >"$log" 2>&1 ||
    { cat "$log"; return 1; }
  (cd "$via/build" && tests/optim/test_optim --gtest_brief=1 --gtest_filter="$filter_optim" &&
     tests/cli/test_cli --gtest_brief=1 --gtest_filter="$filter_cli")
  echo "check-clone-paths: $via: passed in $(($(date +%s) - start)) s; $(ccache_results "$stats")"
}

if git -C "$root" status --porcelain | grep -q .; then
  echo "check-clone-paths: note: uncommitted changes in $root are not checked (the clones are of HEAD)"
fi
if [ $# -gt 0 ]; then
  for clone in "$@"; do
    [ ! -e "$clone" ] || { echo "check-clone-paths: $clone exists; name a new folder" >&2; exit 2; }
    made+=("$clone")
    check "$clone"
  done
  exit 0
fi
clone=$(mktemp -d "$HOME/wbtune check é.XXXXXX")  # a space, a non-ASCII letter, directly below $HOME
made+=("$clone" "$clone.link")
ln -s "$clone" "$clone.link"
check "$clone" "$clone.link"
