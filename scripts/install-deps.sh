#!/usr/bin/env bash
# Installs the Debian 12 packages chromaplan needs, and only those that are missing.
# Safe to run repeatedly; needs root (or sudo) only when something is missing.
set -euo pipefail

PACKAGES=(
  cmake ninja-build g++ pkg-config python3
  libeigen3-dev libopencv-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libvtk9-dev libimgui-dev libstb-dev libfreetype-dev libglfw3-dev libosmesa6-dev
  fonts-dejavu-core
  xvfb xauth xdotool
  clang clang-format clang-tidy libclang-rt-14-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
