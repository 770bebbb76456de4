#!/usr/bin/env bash
# Installs the built crass into a temporary prefix, then configures, builds and runs
# tests/consumer against it with find_package(crass). Arguments: the crass build dir and
# its CRASS_SANITIZE list (empty for none): the exported targets must give the consumer
# the same -fsanitize flags and EIGEN_MALLOC_ALREADY_ALIGNED=1 when there is one, and no
# -fsanitize otherwise.
set -euo pipefail
build=$1
sanitize=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S "$here" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$work/prefix" > /dev/null
cmake --build "$work/build"

# The compile and link commands of the consumer, as ninja runs them.
commands=$(ninja -C "$work/build" -t commands consumer)
fail() { echo "consumer: $*" >&2; echo "$commands" >&2; exit 1; }
compile=$(grep -- ' -c ' <<< "$commands") || fail "no compile command"
link=$(grep -- ' -o consumer ' <<< "$commands") || fail "no link command"
if [ -n "$sanitize" ]; then
  grep -q -- "-fsanitize=$sanitize" <<< "$compile" || fail "not compiled with -fsanitize=$sanitize"
  grep -q -- "-DEIGEN_MALLOC_ALREADY_ALIGNED=1" <<< "$compile" ||
    fail "not compiled with EIGEN_MALLOC_ALREADY_ALIGNED=1"
  grep -q -- "-fsanitize=$sanitize" <<< "$link" || fail "not linked with -fsanitize=$sanitize"
  # The object calls the runtimes' checks, and the executable loads the runtimes.
  symbols=$(nm -u "$work/build/CMakeFiles/consumer.dir/main.cpp.o")
  libs=$(ldd "$work/build/consumer")
  IFS=, read -r -a list <<< "$sanitize"
  for s in "${list[@]}"; do
    case $s in address) prefix=__asan_ lib=libasan ;; undefined) prefix=__ubsan_ lib=libubsan ;;
               *) continue ;; esac
    grep -q "$prefix" <<< "$symbols" || fail "main.cpp.o has no $prefix call"
    grep -q "$lib" <<< "$libs" || fail "$lib is not linked"
  done
else
  if grep -q -- "-fsanitize" <<< "$commands"; then fail "built with -fsanitize"; fi
fi
"$work/build/consumer"
