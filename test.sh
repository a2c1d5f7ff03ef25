#!/usr/bin/env bash
# Installs what is missing, builds (Release), and runs the whole test suite; ends with CTest's summary.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps.sh
./scripts/build.sh -DREACHSTIM_BUILD_TESTS=ON
cd build
ctest --output-on-failure -j "$(nproc)" "$@"
