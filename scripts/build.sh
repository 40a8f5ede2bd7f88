#!/usr/bin/env bash
# Configures and builds ganglion in build/ (Release, ccache, -j2).
# Usage: scripts/build.sh [extra cmake args...]   Environment: BUILD_DIR, JOBS.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-2}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$BUILD_DIR" -j"$JOBS"
