#!/usr/bin/env bash
# Installs the Debian 12 packages wbtune needs. Idempotent: does nothing when all are present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libmujoco-dev libqhull-dev          # physics and rendering (mujoco's CMake config names qhull's headers)
  libeigen3-dev                       # linear algebra
  libnlopt-cxx-dev                    # continuous optimisation
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libtinyxml2-dev                     # URDF import: edits the MJCF that MuJoCo makes of a URDF
  libgtest-dev libgmock-dev libbenchmark-dev
  libalglib-dev                       # reference QP solver, linked into the tests only
  libosmesa6-dev libegl-dev libgl-dev libpng-dev   # headless off-screen rendering and PNG output
  gnuplot-nox                         # report figures (pngcairo terminal, run as a subprocess)
  ffmpeg                              # movies (H.264 MP4; raw frames piped to it as a subprocess)
  pybind11-dev python3-dev python3-numpy python3-pytest   # the Python module (python/) and its tests
  libopenmpi-dev openmpi-bin           # optional: sweeps over MPI ranks (mpirun; CMake option WBTUNE_MPI)
  libcpp-httplib-dev                  # `wbtune serve`: trials over HTTP from a robot computer
  libsqlite3-dev                      # experience stores: trials shared by runs, processes and MPI ranks
  clang libclang-rt-14-dev            # the scenario-loader fuzzer: clang with libFuzzer (scripts/run-fuzz.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
