#!/usr/bin/env bash
# Installs the Debian 12 packages uavsim needs, skipping those already present.
# Idempotent: safe to run on every build. Needs root (or sudo) only when something is missing.
# Usage: install-deps.sh [fuzz|package]; "fuzz" adds clang 14 and its libFuzzer runtime
# (scripts/fuzz.sh), "package" debootstrap (scripts/test-package.sh's fresh Debian root).
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config dpkg-dev clang-format
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev libompl-dev libfftw3-dev
  libosmesa6-dev libgl-dev libimgui-dev libstb-dev fonts-dejavu-core
  ffmpeg zlib1g-dev
  libx11-dev xvfb xauth
  slurm-wlm munge python3-matplotlib
  pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas libgeographiclib-dev gdal-bin
)
case "${1:-}" in
  fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;
  package) packages+=(debootstrap) ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
