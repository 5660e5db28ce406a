#!/usr/bin/env bash
# Installs every Debian 12 package that Glissade's build, tests and headless/GUI runs need.
# Idempotent: when everything is present it prints nothing and exits 0.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libtinyxml2-dev libfcl-dev libccd-dev libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  liburdfdom-dev liburdfdom-headers-dev libassimp-dev
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-svg-dev qt6-qpa-plugins
  libosmesa6-dev libgl-dev libgl1-mesa-dri libglx-mesa0 libpng-dev libjpeg62-turbo-dev libstb-dev libmeshoptimizer-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libmujoco-dev libqhull-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth ffmpeg fonts-dejavu-core python3
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
