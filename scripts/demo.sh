#!/usr/bin/env bash
# Quick start (a): install what is missing, build what the demo needs, run the main demo.
# Only the demo, the `ganglion` program and the plugins the demo's graph loads are built (not
# the test suites: scripts/test.sh builds those). One line per step, so a first run on a fresh
# machine shows where it is.
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD} CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-true}
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-2}
step() { printf '\n== demo: %s (%ds)\n' "$1" "$SECONDS"; }

step "1/4 dependencies (Debian packages; nothing is installed twice)"
bash scripts/deps.sh
step "2/4 configure ($BUILD_DIR/, Release, ccache)"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release >/dev/null
step "3/4 build the demo, the ganglion program and the plugins the demo loads (-j$JOBS)"
cmake --build "$BUILD_DIR" -j"$JOBS" --target ganglion-demo ganglion
step "4/4 run: the Panda reach in MuJoCo (configs/panda/reach.yaml)"
"./$BUILD_DIR/bin/ganglion-demo"
