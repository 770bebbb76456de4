#!/usr/bin/env bash
# `pip install .` from the checkout works: builds the wheel (only crass._core and the
# C++ libraries it links: no tests, tools or viewer), installs it into a scratch
# folder and fills a scan with it from there.
#   pip_install_check.sh PYTHON SOURCE_DIR MAIN_BUILD_DIR
# It builds in MAIN_BUILD_DIR-pip (the same depth) with the main build's compiler,
# launcher and CRASS_WERROR, so a ccache launcher serves every object the main build
# compiled: the C++ is not compiled twice.
set -euo pipefail
python="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")" root=$2 main=$3
cached() { sed -n "s/^$1:[A-Z]*=//p" "$main/CMakeCache.txt"; }
target=$(mktemp -d)
trap 'rm -rf "$target"' EXIT
settings=(--config-settings=build-dir="$main-pip")
for name in CMAKE_CXX_COMPILER CMAKE_CXX_COMPILER_LAUNCHER CRASS_WERROR; do
  value=$(cached $name)
  [ -z "$value" ] || settings+=(--config-settings=cmake.define.$name="$value")
done
"$python" -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation \
  --target "$target" "${settings[@]}" "$root"
test -x "$target/bin/crass-dask"
cd "$target"
PYTHONPATH="$target" "$python" - "$target" <<'PY'
import sys

import numpy as np

import crass

assert crass.__file__.startswith(sys.argv[1]), crass.__file__
n = 4000
i = np.arange(n) + 0.5
polar, azimuth = np.arccos(1 - 2 * i / n), np.pi * (1 + 5 ** 0.5) * i
sphere = 30 * np.c_[np.cos(azimuth) * np.sin(polar), np.sin(azimuth) * np.sin(polar), np.cos(polar)]
scan = sphere[np.linalg.norm(sphere - [0, 0, 30], axis=1) > 6]  # one hole at the pole
result = crass.fill(scan)
assert result.report["summary"]["filled"] == 1, result.report["summary"]
print(f"pip install . ok: {crass.__file__}: {result}")
PY
