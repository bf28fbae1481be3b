#!/usr/bin/env bash
# Issue 34: runs the results-folder and command-line tests from clones of this checkout's HEAD
# at places unlike the developer's: one directly below $HOME (so --out of its parent is the home
# folder as well as an ancestor of the checkout), and one below a folder whose name has a space
# and a non-ASCII letter, configured and built through a symbolic link to it.
# Usage: scripts/check-clone-paths.sh [CLONE_DIR...]
#   Without arguments, the two clones above (made with mktemp, never an existing folder); with
#   arguments, one clone at each CLONE_DIR (which must not exist yet), built at its own path.
# Each clone builds only wbtune, test_cli and test_optim, with the options of run-tests.sh's
# stage 1, so ccache serves every file but those that embed the checkout's path (see
# wbtune_source_dir_for in cmake/wbtune.cmake). Uncommitted changes are not in the clones.
# The clones are removed at the end, also when a step fails. Prints each clone's time and
# ccache's hits and misses (other builds on the machine at the same time count too).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
filter_optim='ResultsFolder.*'
filter_cli='*BadCommandLine*:GoodCommandLine.*'
made=()
cleanup() { for dir in "${made[@]}"; do rm -rf -- "$dir"; done; }
trap cleanup EXIT

ccache_count() {  # hits or misses so far ("" without ccache)
  command -v ccache >/dev/null || return 0
  ccache --print-stats | awk -v want="$1" '
    want == "hits" && ($1 == "direct_cache_hit" || $1 == "preprocessed_cache_hit") { n += $2 }
    want == "misses" && $1 == "cache_miss" { n += $2 }
    END { print n + 0 }'
}

# check CLONE_DIR [BUILD_VIA]: clones HEAD into CLONE_DIR, builds it through BUILD_VIA (the
# clone's path or a link to it), runs the tests there.
check() {
  local clone=$1 via=${2:-$1} start hits misses log
  start=$(date +%s)
  log=$(mktemp)
  made+=("$log")
  hits=$(ccache_count hits) misses=$(ccache_count misses)
  git clone --quiet --no-checkout "$root" "$clone"
  git -C "$clone" fetch --quiet "$root" HEAD  # HEAD even when detached or on no branch
  git -C "$clone" checkout --quiet --detach FETCH_HEAD
  WBTUNE_BUILD_TARGETS="wbtune test_cli test_optim" \
    "$via/scripts/build.sh" "$via/build" -DWBTUNE_BUILD_TESTS=ON -DWBTUNE_PYTHON=ON >"$log" 2>&1 ||
    { cat "$log"; return 1; }
  (cd "$via/build" && tests/optim/test_optim --gtest_brief=1 --gtest_filter="$filter_optim" &&
     tests/cli/test_cli --gtest_brief=1 --gtest_filter="$filter_cli")
  echo "check-clone-paths: $via: passed in $(($(date +%s) - start)) s; ccache hits" \
       "$(($(ccache_count hits) - hits)), misses $(($(ccache_count misses) - misses))"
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
home_clone=$(mktemp -d "$HOME/wbtune-clone-check.XXXXXX")
made+=("$home_clone")
check "$home_clone"
spaced=$(mktemp -d "${TMPDIR:-/tmp}/with space é.XXXXXX")
made+=("$spaced")
ln -s "$spaced/wbtune" "$spaced/link to wbtune"
check "$spaced/wbtune" "$spaced/link to wbtune"
