#!/usr/bin/env bash
# Builds the Debian package of ReachStim: build-package/reachstim_VERSION_amd64.deb (Release, without the
# tests; its own build folder, so a test build in build/ is left as it is).
# Install it with: apt install ./build-package/reachstim_*.deb
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build-package -G Ninja -DCMAKE_BUILD_TYPE=Release -DREACHSTIM_BUILD_TESTS=OFF "$@" >/dev/null
cmake --build build-package -j "$(nproc)"
cd build-package
rm -f reachstim_*.deb
cpack -G DEB -B "$PWD/cpack" >/dev/null
mv cpack/reachstim_*.deb .
echo "package: $PWD/$(ls reachstim_*.deb)"
