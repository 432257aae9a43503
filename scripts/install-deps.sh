#!/usr/bin/env bash
# Installs every Debian 12 package that TagMesh's build, demo and tests need.
# Idempotent: when everything is present it only checks and exits (about a second).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libinsighttoolkit5-dev libgdcm-tools dcmtk
  libvtk9-dev
  libopencv-dev
  libeigen3-dev libsuitesparse-dev libopenblas0-pthread
  libcgal-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libexpat1-dev
  xvfb xauth libgl1-mesa-dri time chromium
  clang libclang-rt-14-dev llvm
  python3-numpy python3-matplotlib
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  SUDO="sudo"
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
