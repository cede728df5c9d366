#!/usr/bin/env bash
# Second command of README: install what is missing, check the C++ formatting
# (tools/check_format.sh), build, run the whole test suite (CTest;
# every Vulkan test runs under the Khronos validation layer), then the sanitizer build's suites
# (tools/test_sanitize.sh) and a bounded fuzz run (tools/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
# Each step's wall-clock time on stderr, then all of them at the end (a CI run must stay well
# within its time).
STEPS=()
step() {  # name command...
  local name=$1 start=$SECONDS
  shift
  "$@"
  STEPS+=("$name $((SECONDS - start)) s")
  echo "texfilter: test: $name took $((SECONDS - start)) s" >&2
}
step deps tools/deps.sh
step format tools/check_format.sh
step build tools/build.sh
step gallery tools/gallery_textures.sh
step ctest ctest --preset default --test-dir "${BUILD_DIR:-build}" -j "$(nproc)"
# The sanitizer pass and a bounded fuzz run (TEXFILTER_QUICK=1 skips both).
if [[ "${TEXFILTER_QUICK:-0}" != 1 ]]; then
  step sanitize tools/test_sanitize.sh
  # A fixed seed and input count: the same amount of fuzzing on every machine, however fast
  # (tools/fuzz.sh alone explores for a time, with a random seed).
  step fuzz env FUZZ_SEED="${FUZZ_SEED:-1}" FUZZ_SCENE_RUNS="${FUZZ_SCENE_RUNS:-20000}" \
    FUZZ_IMAGE_RUNS="${FUZZ_IMAGE_RUNS:-5000}" tools/fuzz.sh
fi
summary=$(printf '%s, ' "${STEPS[@]}")
echo "texfilter: test: passed in $SECONDS s (${summary%, })" >&2
