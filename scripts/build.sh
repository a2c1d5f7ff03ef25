#!/usr/bin/env bash
# Configures and builds ReachStim (Release) into build/. Usage: scripts/build.sh [extra cmake args]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
# Two cores, and Eigen-heavy files need ~1 GB each: two jobs is the right number here.
cmake --build build -j "$(nproc)"
