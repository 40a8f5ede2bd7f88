#!/usr/bin/env bash
# Configures and builds ganglion in build/ (Release, ccache, -j2).
# Usage: scripts/build.sh [extra cmake args...]   Environment: BUILD_DIR, JOBS.
set -euo pipefail
cd "$(dirname "$0")/.."
# Paths relative to the checkout in ccache's hashes, so that a fresh clone
# elsewhere (as CI makes) hits the cache of an earlier one.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
export CCACHE_NOHASHDIR=${CCACHE_NOHASHDIR:-true}
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-2}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$BUILD_DIR" -j"$JOBS"
