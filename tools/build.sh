#!/usr/bin/env bash
# Installs what is missing, then configures and builds texfilter into build/ (Release with
# debug info). BUILD_DIR and CMAKE_ARGS override the folder and add CMake options.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/deps.sh
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo ${CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
