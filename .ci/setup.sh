#!/usr/bin/env bash
# Sets crass up on a fresh Debian 12 machine: installs the missing Debian packages,
# builds in ./build (Release, warnings as errors), then
#   demo  generates a scan with cavities (no downloads) and fills it with `crass fill`, or
#   test  checks that `pip install .` works, then runs the whole test suite with ctest
#         (including the out-of-tree consumer and the Python package's pytest suites).
# The Python package is built inside the same CMake build (python/), in a venv of
# Debian's python3 ($CRASS_VENV, default ./.venv) with python/requirements.txt from pip.
set -euo pipefail
mode=${1:-demo}
case $mode in demo|test) ;; *) echo "usage: $0 demo|test" >&2; exit 2 ;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
build=${CRASS_BUILD_DIR:-$root/build}

packages=(g++ cmake ninja-build pkg-config libpcl-dev libeigen3-dev libflann-dev libboost-dev
          libyaml-cpp-dev catch2 xvfb xauth libgl1-mesa-dri python3 python3-venv python3-dev ccache)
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

# Debian's python3, not whatever python3 comes first on PATH (pyenv, conda).
venv=${CRASS_VENV:-$root/.venv}
[ -x "$venv/bin/python" ] || /usr/bin/python3 -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$root/python/requirements.txt"

# ccache: a rebuild, and the `pip install .` check below, reuse the objects.
launcher=""
command -v ccache > /dev/null && launcher=ccache
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCRASS_WERROR=ON \
      ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher} \
      -DCRASS_BUILD_PYTHON=ON -DPython_EXECUTABLE="$venv/bin/python"
cmake --build "$build" --parallel "$(nproc)"

if [ "$mode" = demo ]; then
  cd "$build"
  ./tools/crass-demo --scan demo_scan.ply -o demo_library_filled.ply > /dev/null
  ./tools/crass fill demo_scan.ply -o demo_filled.ply
else
  bash "$root/python/tests/pip_install_check.sh" "$venv/bin/python" "$root" "$build"
  ctest --test-dir "$build" --output-on-failure --timeout 900
fi
