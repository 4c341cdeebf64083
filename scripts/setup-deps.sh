#!/usr/bin/env bash
# Installs the Debian 12 packages csgc builds and tests with. Idempotent: when
# everything is present it only checks (about a second) and installs nothing.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config python3
  libglfw3-dev libosmesa6-dev libegl-dev libgl-dev libopengl-dev
  libopenexr-dev libembree-dev libtbb-dev libpng-dev glslang-tools
  libgtest-dev libbenchmark-dev libcli11-dev libfmt-dev libimgui-dev
  xvfb xauth clang libclang-rt-14-dev gnuplot-nox
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
