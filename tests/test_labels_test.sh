#!/usr/bin/env bash
# Every GoogleTest suite of tests/*.cpp is named in tests/test_labels.cmake's Vulkan list or its
# host list, and not in both: a new suite without a label would otherwise run in the sanitizer
# pass's leak-checked half (which must not touch the device) or be missed by `ctest -L vulkan`.
# Every suite its other lists (input, slow, sanitize, swiftshader) name exists: a misspelt one would silently
# drop a suite from `ctest -L input` or from the sanitizer build.
# Usage: test_labels_test.sh SOURCE_DIR
set -euo pipefail
src=${1:?usage: test_labels_test.sh SOURCE_DIR}
labels=$src/tests/test_labels.cmake
list() { sed -n "/set(TEXFILTER_$1_SUITES/,/)/p" "$labels" | tr '() ' '\n\n\n' | grep -v -e '^set$' -e '^TEXFILTER_' -e '^$' | sort -u; }
vulkan=$(list VULKAN)
host=$(list HOST)
status=0
for suite in $(grep -ho '^TEST\(_F\|_P\)\?([A-Za-z0-9_]*' "$src"/tests/*.cpp | sed 's/.*(//' | sort -u); do
  in_vulkan=$(grep -cx "$suite" <<<"$vulkan" || true)
  in_host=$(grep -cx "$suite" <<<"$host" || true)
  if [[ $in_vulkan == 0 && $in_host == 0 ]]; then
    echo "tests/test_labels.cmake: suite $suite is in neither TEXFILTER_VULKAN_SUITES nor TEXFILTER_HOST_SUITES"
    status=1
  elif [[ $in_vulkan != 0 && $in_host != 0 ]]; then
    echo "tests/test_labels.cmake: suite $suite is in both TEXFILTER_VULKAN_SUITES and TEXFILTER_HOST_SUITES"
    status=1
  fi
done
suites=$(grep -ho '^TEST\(_F\|_P\)\?([A-Za-z0-9_]*' "$src"/tests/*.cpp | sed 's/.*(//' | sort -u)
for list_name in INPUT SLOW SANITIZE SWIFTSHADER; do
  for suite in $(list $list_name); do
    if ! grep -qx "$suite" <<<"$suites"; then
      echo "tests/test_labels.cmake: TEXFILTER_${list_name}_SUITES names $suite, which no tests/*.cpp defines"
      status=1
    fi
  done
done
# The SwiftShader runs are device tests: a host suite there would run twice for nothing.
for suite in $(list SWIFTSHADER); do
  if ! grep -qx "$suite" <<<"$vulkan"; then
    echo "tests/test_labels.cmake: TEXFILTER_SWIFTSHADER_SUITES names $suite, which is not in TEXFILTER_VULKAN_SUITES"
    status=1
  fi
done
exit $status
