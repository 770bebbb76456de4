#!/usr/bin/env bash
# Checks that the C++ files git tracks are formatted as .clang-format says: runs
# `clang-format --dry-run --Werror` over them and exits non-zero naming the files that
# are not (fix with `clang-format -i FILE`). Run from anywhere; $CLANG_FORMAT picks the
# binary (default clang-format; the style is written for version 14, Debian 12's).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
clang_format=${CLANG_FORMAT:-clang-format}
command -v "$clang_format" > /dev/null || { echo "check_format: $clang_format not found" >&2; exit 2; }

# Files left out of the check (none today; list a path here, with the reason, to skip it).
excluded=()

cd "$root"
git rev-parse --is-inside-work-tree > /dev/null 2>&1 ||
  { echo "check_format: $root is not a git checkout (the files are git's list)" >&2; exit 2; }
files=()
while IFS= read -r file; do
  for skip in ${excluded[@]+"${excluded[@]}"}; do
    [ "$file" = "$skip" ] && continue 2
  done
  files+=("$file")
done < <(git ls-files '*.cpp' '*.h' '*.hpp')

# One clang-format for every file; its messages start with the file's name.
bad=()
if ! messages=$("$clang_format" --dry-run --Werror "${files[@]}" 2>&1); then
  mapfile -t bad < <(printf '%s\n' "$messages" | grep -o '^[^:]*\.\(cpp\|h\|hpp\):[0-9]*:[0-9]*: error' |
                     cut -d: -f1 | sort -u)
  ((${#bad[@]})) || { printf '%s\n' "$messages" >&2; exit 2; }
fi

if ((${#bad[@]})); then
  echo "check_format: ${#bad[@]} file(s) not formatted as .clang-format says:" >&2
  printf '  %s\n' "${bad[@]}" >&2
  echo "fix with: clang-format -i FILE (clang-format $("$clang_format" --version | grep -o '[0-9]*\.[0-9.]*' | head -1))" >&2
  exit 1
fi
echo "check_format: every C++ file is formatted"
