#!/usr/bin/env bash
# Configures and builds wbtune. Usage: scripts/build.sh [BUILD_DIR] [extra cmake args...]
# Default BUILD_DIR is build/ (Release); the executable ends up at BUILD_DIR/wbtune, the Python
# module in BUILD_DIR/python/. WBTUNE_BUILD_TARGETS="wbtune ..." builds only those targets
# (default: everything the configuration enables).
# Uses ccache when it is installed (CCACHE_BASEDIR makes checkouts in different folders share it).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$root/build}
shift || true
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$(dirname "$root")}
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" >/dev/null
targets=()
for target in ${WBTUNE_BUILD_TARGETS:-}; do targets+=(--target "$target"); done
cmake --build "$dir" -j"$(nproc)" "${targets[@]}"
