#!/usr/bin/env bash
# The test suite's AddressSanitizer + UndefinedBehaviorSanitizer pass (tools/test.sh runs it after
# the normal one). It builds a second folder with TEXFILTER_SANITIZE=ON (SANITIZE_BUILD_DIR,
# default build-asan) at -O0 with line tables only, the quickest to compile, and compiles just
# the test suites tests/CMakeLists.txt lists for it: input handling, the command line, golden
# images, and the paths that move host memory into and out of buffers.
# Leaks: the suites that never touch Vulkan run first with LeakSanitizer on, so our own code is
# leak-checked (fuzz/lsan.supp names the one OpenImageIO leak they reach). Everything then runs through CTest (with the golden images) with leak detection
# off: lavapipe and LLVM keep allocations until exit, and the Vulkan loader unloads the driver
# before LeakSanitizer runs, so those stacks cannot even be named in a suppression.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${SANITIZE_BUILD_DIR:-build-asan}
cmake --preset sanitize -B "$BUILD" ${CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD" -j "$(nproc)"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
echo "texfilter: sanitize: suites without Vulkan, leak-checked" >&2
ASAN_OPTIONS="detect_leaks=1:halt_on_error=1" LSAN_OPTIONS="suppressions=$(pwd)/fuzz/lsan.supp" \
  "$BUILD/tests/texfilter_tests" --gtest_brief=1 \
  --gtest_filter='SceneParser*:FuzzRegression*:SanitizeTexels*:ReactionDiffusionTwin*:ReactionDiffusionScene*:Gallery*:Mesh*'
echo "texfilter: sanitize: all sanitizer suites and the golden images (CTest)" >&2
# The "sanitize" test preset: leak detection off.
ctest --preset sanitize --test-dir "$BUILD" -j "$(nproc)"

