#!/usr/bin/env bash
# Sets crass up on a fresh Debian 12 machine: installs the missing Debian packages,
# builds in ./build (Release, warnings as errors), then
#   demo      generates a scan with cavities (no downloads) and fills it with `crass fill`,
#   test      checks the C++ formatting (.ci/check_format.sh, when clang-format is there),
#             checks that `pip install .` works, then runs the whole test suite with ctest
#             (including the out-of-tree consumer and the Python package's pytest suites), or
#   sanitize  builds in ./build-asan with -fsanitize=address,undefined (-O1, no viewer,
#             bench or Python) and runs the C++ test suite there, the consumer included;
#             a sanitizer report of any process fails it (docs/reliability.md).
# The Python package is built inside the same CMake build (python/), in a venv of
# Debian's python3 ($CRASS_VENV, default ./.venv) with python/requirements.txt from pip.
set -euo pipefail
mode=${1:-demo}
case $mode in demo|test|sanitize) ;; *) echo "usage: $0 demo|test|sanitize" >&2; exit 2 ;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
build=${CRASS_BUILD_DIR:-$root/build}
# lap NAME: prints the seconds since the previous lap (or the start) as "MODE: NAME: N s".
lap_start=$SECONDS
lap() { echo "$mode: $1: $((SECONDS - lap_start)) s"; lap_start=$SECONDS; }

packages=(g++ cmake ninja-build pkg-config libpcl-dev libeigen3-dev libflann-dev libboost-dev
          libyaml-cpp-dev catch2 xvfb xauth libgl1-mesa-dri python3 python3-venv python3-dev ccache
          clang-format)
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
# ccache makes a second CI run on the same machine mostly cache hits.
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
lap packages

if [ "$mode" = sanitize ]; then
  build=${CRASS_ASAN_BUILD_DIR:-$root/build-asan}
  # -O1 keeps the instrumented build and its tests fast; NDEBUG as in the release build,
  # so the suite checks the code that ships (asserts of PCL and Eigen headers off).
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
        -DCRASS_WERROR=ON -DCRASS_SANITIZE=address,undefined -DCRASS_BUILD_VIEWER=OFF \
        -DCRASS_BUILD_BENCH=OFF "${launcher[@]}"
  cmake --build "$build" --parallel "$(nproc)"
  lap build
  # A report of any process (the tests and the crass binaries they run, whose stderr a
  # test may capture and whose exit status it may expect to be non-zero) fails the
  # stage, even when every test passed: ASan writes its reports to files here, and UBSan
  # aborts (exit 1 would look like a handled failure to a test that expects one); what
  # reaches a test's output is in ctest's log. (GCC 12's UBSan ignores log_path when it
  # runs inside the ASan runtime, hence the log.)
  logs=$build/sanitizer-reports
  rm -rf "$logs" && mkdir -p "$logs"
  # detect_leaks=0: PCL and OpenMP keep process-lifetime allocations. The allocator
  # limit bounds what a test may take, as RLIMIT_AS does in the release build; past it
  # operator new throws std::bad_alloc, as it would without the sanitizer.
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:allocator_may_return_null=1:max_allocation_size_mb=4096:log_path=$logs/asan
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:abort_on_error=1
  status=0
  ctest --test-dir "$build" --output-on-failure --timeout 1500 -j "$(nproc)" || status=$?
  lap tests
  for f in "$logs"/*; do
    [ -e "$f" ] && { echo "== $f" >&2; cat "$f" >&2; }
  done
  pattern='ERROR: AddressSanitizer|ERROR: UndefinedBehaviorSanitizer|runtime error: '
  if grep -q -r -E "$pattern" "$logs" "$build/Testing/Temporary/LastTest.log"; then
    grep -E "$pattern" "$build/Testing/Temporary/LastTest.log" >&2 || true
    echo "sanitize: sanitizer reports (above) fail the stage" >&2
    exit 1
  fi
  exit "$status"
fi

# Debian's python3, not whatever python3 comes first on PATH (pyenv, conda).
venv=${CRASS_VENV:-$root/.venv}
[ -x "$venv/bin/python" ] || /usr/bin/python3 -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$root/python/requirements.txt"

# The formatting check first: it takes seconds, the build minutes.
if [ "$mode" = test ] && command -v clang-format > /dev/null; then
  bash "$root/.ci/check_format.sh"
  lap format
fi

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCRASS_WERROR=ON "${launcher[@]}" \
      -DCRASS_BUILD_PYTHON=ON -DPython_EXECUTABLE="$venv/bin/python"
cmake --build "$build" --parallel "$(nproc)"
lap build

if [ "$mode" = demo ]; then
  cd "$build"
  ./tools/crass-demo --scan demo_scan.ply -o demo_library_filled.ply > /dev/null
  ./tools/crass fill demo_scan.ply -o demo_filled.ply
else
  bash "$root/python/tests/pip_install_check.sh" "$venv/bin/python" "$root" "$build"
  lap "pip install check"
  ctest --test-dir "$build" --output-on-failure --timeout 900
  lap tests
fi
