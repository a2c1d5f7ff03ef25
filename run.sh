#!/usr/bin/env bash
# The main job: installs what is missing, builds (Release), and starts ReachStim on the virtual
# patient. With no display it runs a headless drinking-task trial and writes its report instead.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps.sh
./scripts/build.sh
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec ./build/bin/reachstim "$@"
fi
out="${REACHSTIM_OUT:-$PWD/trial-output}"
echo "run.sh: no display; running a headless drinking trial into $out"
exec ./build/bin/reachstim-cli trial --subject S1 --task drinking --out "$out" "$@"
