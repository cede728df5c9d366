#!/usr/bin/env bash
# The test suite's AddressSanitizer + UndefinedBehaviorSanitizer pass (tools/test.sh runs it after
# the normal one). It builds a second folder with TEXFILTER_SANITIZE=ON (SANITIZE_BUILD_DIR,
# default build-asan) at -O0 with line tables only, the quickest to compile, and compiles just
# the files of the test suites labelled `sanitize` in tests/test_labels.cmake (a new suite needs
# only the label): input handling, the command line, golden images, and the paths that move host
# memory into and out of buffers. The two passes select by CTest label (tests/test_labels.cmake):
# leaks: the tests without the `vulkan` label run first with LeakSanitizer on, so
# our own code is leak-checked (fuzz/lsan.supp names the one OpenImageIO leak they reach). The
# `vulkan` ones (with the golden images) then run with leak detection off: lavapipe and LLVM keep
# allocations until exit, and the Vulkan loader unloads the driver before LeakSanitizer runs, so
# those stacks cannot even be named in a suppression.
set -euo pipefail
cd "$(dirname "$0")/.."
# With ccache as the compiler launcher, the precompiled headers (TEXFILTER_PCH) are cached only
# with this sloppiness (ccache's manual, "Precompiled headers").
export CCACHE_SLOPPINESS=${CCACHE_SLOPPINESS:-pch_defines,time_macros}
BUILD=${SANITIZE_BUILD_DIR:-build-asan}
cmake --preset sanitize -B "$BUILD" ${CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD" -j "$(nproc)"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
echo "texfilter: sanitize: tests without Vulkan, leak-checked (ctest -LE 'vulkan|golden')" >&2
# In parallel: none of these tests has a wall-clock bound (the million-object scene test lost its
# own; tests/scene_parser_test.cpp).
ASAN_OPTIONS="detect_leaks=1:halt_on_error=1" LSAN_OPTIONS="suppressions=$(pwd)/fuzz/lsan.supp" \
  ctest --test-dir "$BUILD" --output-on-failure --timeout 900 -LE "vulkan|golden" -j "$(nproc)"
echo "texfilter: sanitize: the Vulkan tests and the golden images (ctest -L 'vulkan|golden')" >&2
# The "sanitize" test preset: leak detection off, the tests labelled vulkan or golden.
ctest --preset sanitize --test-dir "$BUILD" -j "$(nproc)"

