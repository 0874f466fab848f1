#!/usr/bin/env bash
# One-time and every-time set-up: installs the Debian packages the project needs when any is
# missing (as root, with apt-get), then configures and builds into build/.
# Usage: scripts/setup.sh [TARGET...]   (default: everything; `alpha` is what the Alpha
# mission runs, see missions/CMakeLists.txt)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake ninja-build ccache pkg-config g++ clang libclang-rt-14-dev
  libboost1.81-dev libboost-test1.81-dev libboost-json1.81-dev libboost-program-options1.81-dev
  libboost-filesystem1.81-dev libboost-system1.81-dev libboost-thread1.81-dev libboost-url1.81-dev libboost-iostreams1.81-dev
  libeigen3-dev liblcm-dev liblcm-bin libosmesa6-dev
  chromium  # pMarineViewer's browser tests and benchmark (headless)
  iproute2  # ip netns: pShare tests between network namespaces
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

build_type=${BUILD_TYPE:-Release}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="$build_type" >/dev/null
cmake --build build -j"$(nproc)" ${1:+--target "$@"}
