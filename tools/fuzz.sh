#!/usr/bin/env bash
# Fuzzes the scene parser and image loading with libFuzzer (clang, ASan + UBSan):
#   tools/fuzz.sh [SECONDS]   SECONDS per target (default 300: the long run; CI runs a fixed
#                             number of inputs instead, through tools/test.sh). FUZZ_BUILD_DIR
#                             overrides the folder (build-fuzz); FUZZ_SEED fixes libFuzzer's seed
#                             (default 0: a new random seed each run); FUZZ_SCENE_RUNS and
#                             FUZZ_IMAGE_RUNS replace the time limit by a number of inputs per
#                             target (CI: seed 1, 20000 scenes, 5000 images), the same amount of
#                             fuzzing on a fast machine and a slow one. The inputs still differ
#                             from run to run: the seed images carry oiiotool's time stamps and
#                             libFuzzer learns from comparisons that see heap addresses.
# First every input that once crashed (tests/data/fuzz/<target>/) is run again, then each target
# fuzzes from seeds (the repository's scenes; tiny images of each accepted format made by oiiotool) and the
# corpus kept in the build folder, then the image corpus is replayed leak-checked. A new crash is
# written to FUZZ_BUILD_DIR/artifacts/: add it to tests/data/fuzz/<target>/ with the fix, so it
# stays a test (tests/fuzz_regression_test.cpp replays those files in the normal test suite too).
set -euo pipefail
cd "$(dirname "$0")/.."
TIME=${1:-300}
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
if ! command -v clang++ >/dev/null; then
  echo "texfilter: fuzzing needs clang and its libFuzzer runtime: apt-get install clang libclang-rt-14-dev" >&2
  exit 2
fi
# A folder configured by `cmake -S fuzz` before the "fuzz" preset existed has another source
# folder in its cache: that cache is started afresh (the corpus stays).
if grep -qs '^CMAKE_HOME_DIRECTORY:INTERNAL=.*/fuzz$' "$BUILD/CMakeCache.txt"; then rm -rf "$BUILD/CMakeCache.txt" "$BUILD/CMakeFiles"; fi
cmake --preset fuzz -B "$BUILD" ${CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD" -j "$(nproc)" >"$BUILD/build.log" 2>&1 || { tail -30 "$BUILD/build.log" >&2; exit 1; }

mkdir -p "$BUILD"/seeds/scene "$BUILD"/seeds/image "$BUILD"/corpus/scene "$BUILD"/corpus/image "$BUILD"/artifacts
cp scenes/*.json scenes/gallery/*.json "$BUILD"/seeds/scene/
if compgen -G "scenes/stress/*.json" >/dev/null; then cp scenes/stress/*.json "$BUILD"/seeds/scene/; fi
# Image seeds, several of each accepted format (src/texture/image_formats.h: PNG, JPEG, OpenEXR,
# TIFF, Radiance HDR; other formats are refused before any decoder runs): the fuzzer's first byte
# picks the extension (its kExtensions order), the rest is the file.
seed() {  # index name extension oiiotool-arguments...
  local index=$1 name=$2 ext=$3
  shift 3
  oiiotool "$@" -o "$BUILD/seeds/s.$ext" 2>/dev/null || { echo "texfilter: fuzz: cannot write the $name seed" >&2; exit 1; }
  { printf "\\x$(printf %02x "$index")"; cat "$BUILD/seeds/s.$ext"; } >"$BUILD/seeds/image/$name"
}
rm -f "$BUILD"/seeds/image/*
seed 0 png-rgba8 png --pattern checker 8x8 4 -d uint8
seed 0 png-grey16 png --pattern checker 8x8 1 -d uint16
seed 0 png-rgb png --pattern checker 8x8 3 -d uint8 --attrib png:compressionLevel 9
seed 1 exr-half exr --pattern checker 8x8 4 -d half
seed 1 exr-float-tiled exr --pattern checker 8x8 3 -d float --tile 4 4 --compression zip
seed 1 exr-piz exr --pattern checker 8x8 4 -d half --compression piz
seed 2 tif-rgb16 tif --pattern checker 8x8 3 -d uint16
seed 2 tif-tiled tif --pattern checker 8x8 4 -d uint8 --tile 16 16 --compression lzw
seed 3 jpg-baseline jpg --pattern checker 8x8 3
seed 3 jpg-progressive jpg --pattern checker 16x16 3 --attrib jpeg:progressive 1
seed 3 jpg-grey jpg --pattern checker 8x8 1
seed 4 hdr-rgb hdr --pattern checker 8x8 3
seed 4 hdr-noise hdr --pattern noise 8x8 3
if maketx "$BUILD/seeds/s.tif" -o "$BUILD/seeds/s.tx" >/dev/null 2>&1; then  # a multi-level TIFF
  { printf '\x02'; cat "$BUILD/seeds/s.tx"; } >"$BUILD/seeds/image/mip-tif"
fi
if maketx "$BUILD/seeds/s.exr" -o "$BUILD/seeds/s-mip.exr" >/dev/null 2>&1; then  # a multi-level EXR
  { printf '\x01'; cat "$BUILD/seeds/s-mip.exr"; } >"$BUILD/seeds/image/mip-exr"
fi

SUPP="suppressions=$(pwd)/fuzz/lsan.supp"
# Full stacks, so the suppressions of third-party leaks match (OpenImageIO has no frame pointers).
LEAKCHECK="fast_unwind_on_malloc=0:malloc_context_size=40"
COMMON=(-rss_limit_mb=2048 -timeout=20 -print_final_stats=1 -seed="${FUZZ_SEED:-0}")

echo "texfilter: fuzz: replaying the inputs that crashed before" >&2
for target in scene image; do
  exe="$BUILD/fuzz_scene_parser"; [[ $target == image ]] && exe="$BUILD/fuzz_image_file"
  if compgen -G "tests/data/fuzz/$target/*" >/dev/null; then
    ASAN_OPTIONS=$LEAKCHECK LSAN_OPTIONS=$SUPP "$exe" "${COMMON[@]}" tests/data/fuzz/$target/* 2>"$BUILD/replay-$target.log" ||
      { cat "$BUILD/replay-$target.log" >&2; exit 1; }
  fi
done

# How long each target fuzzes: a number of inputs where given, else seconds.
limit() {  # runs
  if [[ -n $1 ]]; then echo "-runs=$1"; else echo "-max_total_time=$TIME"; fi
}
described() {  # runs
  if [[ -n $1 ]]; then echo "$1 inputs"; else echo "${TIME}s"; fi
}

echo "texfilter: fuzz: scene parser for $(described "${FUZZ_SCENE_RUNS:-}")" >&2
ASAN_OPTIONS=$LEAKCHECK LSAN_OPTIONS=$SUPP "$BUILD/fuzz_scene_parser" "${COMMON[@]}" "$(limit "${FUZZ_SCENE_RUNS:-}")" \
  -max_len=8192 -artifact_prefix="$BUILD/artifacts/scene-" "$BUILD/corpus/scene" "$BUILD/seeds/scene" \
  2>"$BUILD/fuzz-scene.log" || { tail -60 "$BUILD/fuzz-scene.log" >&2; exit 1; }
grep -E "^(Done|stat::number_of_executed_units)" "$BUILD/fuzz-scene.log" >&2 || true

# Image loading runs through OpenImageIO, libpng, OpenEXR, libtiff, ...: fuzzed fast without
# leak checks, then the whole corpus is replayed once with them.
echo "texfilter: fuzz: image loading for $(described "${FUZZ_IMAGE_RUNS:-}")" >&2
ASAN_OPTIONS=detect_leaks=0 "$BUILD/fuzz_image_file" "${COMMON[@]}" "$(limit "${FUZZ_IMAGE_RUNS:-}")" -max_len=65536 \
  -artifact_prefix="$BUILD/artifacts/image-" "$BUILD/corpus/image" "$BUILD/seeds/image" \
  2>"$BUILD/fuzz-image.log" || { tail -60 "$BUILD/fuzz-image.log" >&2; exit 1; }
grep -E "^(Done|stat::number_of_executed_units)" "$BUILD/fuzz-image.log" >&2 || true
ASAN_OPTIONS=$LEAKCHECK LSAN_OPTIONS=$SUPP "$BUILD/fuzz_image_file" "${COMMON[@]}" -runs=0 "$BUILD/corpus/image" \
  2>"$BUILD/replay-corpus.log" || { tail -60 "$BUILD/replay-corpus.log" >&2; exit 1; }
echo "texfilter: fuzz: no crash; corpora: $(ls "$BUILD/corpus/scene" | wc -l) scenes, $(ls "$BUILD/corpus/image" | wc -l) images in $BUILD/corpus" >&2
