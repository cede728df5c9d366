#!/usr/bin/env bash
# Second command of README: install what is missing, build, run the whole test suite (CTest;
# every Vulkan test runs under the Khronos validation layer).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
tools/gallery_textures.sh
cd "${BUILD_DIR:-build}"
ctest --output-on-failure -j "$(nproc)" --timeout 900
