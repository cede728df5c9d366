#!/usr/bin/env bash
# Second command of README: install what is missing, build, run the whole test suite (CTest;
# every Vulkan test runs under the Khronos validation layer), then the sanitizer build's suites
# (tools/test_sanitize.sh) and a bounded fuzz run (tools/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
tools/gallery_textures.sh
(cd "${BUILD_DIR:-build}" && ctest --output-on-failure -j "$(nproc)" --timeout 900)
# The sanitizer pass and a bounded fuzz run (TEXFILTER_QUICK=1 skips both).
if [[ "${TEXFILTER_QUICK:-0}" != 1 ]]; then
  tools/test_sanitize.sh
  FUZZ_SEED=${FUZZ_SEED:-1} tools/fuzz.sh "${FUZZ_SECONDS:-15}"
fi
