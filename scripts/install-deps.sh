#!/usr/bin/env bash
# Installs the Debian 12 packages ReachStim needs to build, run and test.
# Skips apt entirely when every package is already installed.
set -euo pipefail

packages=(
  cmake g++ ninja-build
  qt6-base-dev qt6-serialport-dev qt6-tools-dev qt6-l10n-tools qt6-translations-l10n libqt6sql6-sqlite libqt6sql6-psql
  libqcustomplot-dev libeigen3-dev libopencv-dev
  libmujoco-dev libqhull-dev libgl-dev
  libzmq3-dev cppzmq-dev libmsgpack-cxx-dev libfreenect-dev
  xvfb xauth python3-pandas poppler-utils locales dpkg-dev postgresql
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
else
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# tst_cli_trial_locale runs a trial under a German C locale (decimal comma) to check that the files keep '.'.
if ! locale -a 2>/dev/null | grep -qix 'de_DE\.utf-\?8'; then
  echo "install-deps: generating the locale de_DE.UTF-8"
  $SUDO localedef -i de_DE -f UTF-8 de_DE.UTF-8
fi
