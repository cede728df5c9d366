#!/usr/bin/env bash
# Installs what is missing, then configures (CMakePresets.json's "default": Ninja, Release with
# debug info) and builds texfilter into build/. BUILD_DIR and CMAKE_ARGS override the folder and
# add CMake options.
set -euo pipefail
cd "$(dirname "$0")/.."
# With ccache as the compiler launcher, the precompiled headers (TEXFILTER_PCH) are cached only
# with this sloppiness (ccache's manual, "Precompiled headers").
export CCACHE_SLOPPINESS=${CCACHE_SLOPPINESS:-pch_defines,time_macros}
tools/deps.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake --preset default -B "$BUILD_DIR" ${CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
