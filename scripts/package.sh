#!/usr/bin/env bash
# Builds the Debian package of ReachStim: build/reachstim_VERSION_amd64.deb (Release, without the tests).
# Install it with: apt install ./build/reachstim_*.deb
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh -DREACHSTIM_BUILD_TESTS=OFF
cd build
cpack -G DEB -B "$PWD/package" >/dev/null
deb=$(ls package/reachstim_*.deb)
mv "$deb" .
echo "package: build/$(basename "$deb")"
