#!/usr/bin/env bash
# Quick start (a): install what is missing, build, run the main demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
bash scripts/build.sh
./build/bin/ganglion-demo
