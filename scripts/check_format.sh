#!/usr/bin/env bash
# Checks that every C++ source of the project is formatted as .clang-format says (CI runs it as
# the ctest test "format"); scripts/check_format.sh --fix formats them in place instead.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
mapfile -t files < <(find include src examples benchmarks tests -name '*.hpp' -o -name '*.cpp' | sort)
if [ "${1:-}" = --fix ]; then
  clang-format -i "${files[@]}"
else
  clang-format --dry-run --Werror "${files[@]}"
  echo "format: ${#files[@]} files as .clang-format says"
fi
