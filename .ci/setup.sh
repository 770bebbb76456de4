#!/usr/bin/env bash
# Sets crass up on a fresh Debian 12 machine: installs the missing Debian packages,
# builds in ./build (Release, warnings as errors), then
#   demo  generates a scan with cavities (no downloads) and fills it with `crass fill`, or
#   test  runs the whole test suite with ctest (including the out-of-tree consumer).
set -euo pipefail
mode=${1:-demo}
case $mode in demo|test) ;; *) echo "usage: $0 demo|test" >&2; exit 2 ;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
build=${CRASS_BUILD_DIR:-$root/build}

packages=(g++ cmake ninja-build pkg-config libpcl-dev libeigen3-dev libflann-dev libboost-dev
          libyaml-cpp-dev catch2 xvfb xauth libgl1-mesa-dri)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  echo "installing: ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCRASS_WERROR=ON
cmake --build "$build" --parallel "$(nproc)"

if [ "$mode" = demo ]; then
  cd "$build"
  ./tools/crass-demo --scan demo_scan.ply -o demo_library_filled.ply > /dev/null
  ./tools/crass fill demo_scan.ply -o demo_filled.ply
else
  ctest --test-dir "$build" --output-on-failure --timeout 900
fi
