#!/usr/bin/env bash
# The C++ sources against .clang-format (clang-format 14, Debian 12's): tools/check_format.sh
# lists the files that differ and fails; tools/check_format.sh --fix rewrites them. tools/test.sh
# runs the check first.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null; then
  echo "texfilter: the format check needs clang-format: apt-get install clang-format" >&2
  exit 2
fi
mapfile -t files < <(git ls-files -co --exclude-standard 'src/*.cpp' 'src/*.h' 'tests/*.cpp' 'tests/*.h' 'fuzz/*.cpp' 'fuzz/*.h' 'cmake/*.cpp')
if [[ ${1:-} == --fix ]]; then
  clang-format -i "${files[@]}"
  exit 0
fi
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if ! clang-format --dry-run -Werror "${files[@]}" 2>"$log"; then
  grep -oE '^[^:]+\.(cpp|h):' "$log" | sort -u | sed 's/:$//; s/^/texfilter: not formatted: /' >&2
  echo "texfilter: tools/check_format.sh --fix formats them (.clang-format)" >&2
  exit 1
fi
