#!/usr/bin/env bash
# CTest `install_relocated`: installs the build to a temporary prefix, moves the prefix (so no
# path the install step knew is valid), then runs the installed texfilter from an unrelated
# folder: it renders the default scene, benches a small scene and plots, all from the installed
# shaders, SPIR-V and scripts; and a broken installed shader is reported under the installed path
# (so that is what the program read, not the source tree); the manual page and the bash completion
# are where man(1) and bash-completion look.
#   tests/install_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/texfilter-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "install_relocated: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/staged" >/dev/null
mv "$tmp/staged" "$tmp/moved"
prefix=$(cd "$tmp/moved" && pwd -P)
exe=$prefix/bin/texfilter
data=$prefix/share/texfilter
[[ -x $exe ]] || fail "no executable at $exe"
[[ -x $prefix/libexec/texfilter/texfilter-decode ]] || fail "no texture decoder at $prefix/libexec/texfilter/texfilter-decode"
[[ ! -e $prefix/bin/texfilter-paths.txt ]] || fail "the build tree's path marker was installed"
for f in shaders/filters/trilinear.frag shaders/include/footprint.glsl spirv/filters/trilinear.frag.spv \
         spirv/shader-files.txt scene.schema.json tolerance.schema.json tools/plot_error_vs_time.py tools/plot_error_maps.py \
         scenes/default.json scenes/gallery/01_texture_1d.json; do
  [[ -f $data/$f ]] || fail "missing $data/$f"
done
for f in golden_idiff.py reference_choice_check.py reference_row_cost.py; do
  [[ ! -e $data/tools/$f ]] || fail "a maintainer's script was installed: $data/tools/$f"
done
[[ -f $prefix/share/doc/texfilter/README.md && -f $prefix/share/doc/texfilter/scenes/README.md ]] ||
  fail "docs missing under $prefix/share/doc/texfilter"
# The manual page and the bash completion, where man(1) and bash-completion look for them.
man -l "$prefix/share/man/man1/texfilter.1" 2>/dev/null | grep -q "COMMAND: check" ||
  fail "no manual page at $prefix/share/man/man1/texfilter.1"
MANPATH=$prefix/share/man man -w texfilter >/dev/null 2>&1 || fail "man does not find texfilter under MANPATH"
bash -c "source '$prefix/share/bash-completion/completions/texfilter' && complete -p texfilter" >/dev/null ||
  fail "no bash completion at $prefix/share/bash-completion/completions/texfilter"

mkdir "$tmp/work"
cd "$tmp/work"
"$exe" --verbose render "$data/scenes/default.json" --size 64x48 -o rendered >render.log 2>&1 ||
  { cat render.log; fail "render failed"; }
# The installed shaders are unchanged, so the installed SPIR-V is used and nothing compiles.
grep -qF "shader filters/hardware.frag: prebuilt SPIR-V ($data/spirv)" render.log ||
  { cat render.log; fail "the installed SPIR-V was not used"; }
! grep -q ": compiled (" render.log || { cat render.log; fail "a shader was compiled"; }
for mode in hw-nearest hw-bilinear hw-trilinear hw-aniso-16; do
  [[ -s rendered/default-$mode.png ]] || { cat render.log; fail "render wrote no rendered/default-$mode.png"; }
done
# An image texture (one of those PNGs): decoded by the installed libexec/texfilter/texfilter-decode.
cat >textured.json <<'EOF'
{"image": {"width": 16, "height": 16}, "textures": {"t": {"type": "file", "path": "rendered/default-hw-nearest.png"}},
 "objects": [{"shape": "quad", "texture": "t"}], "filters": ["hw-bilinear"]}
EOF
"$exe" render textured.json -o textured >textured.log 2>&1 || { cat textured.log; fail "render of an image texture failed"; }
[[ -s textured/textured-hw-bilinear.png ]] || { cat textured.log; fail "no image from the image texture"; }

"$exe" bench "$data/scenes/default.json" --size 32x24 --runs 1 --no-peer --filter hw-trilinear,trilinear \
  -o bench >bench.log 2>&1 || { cat bench.log; fail "bench failed"; }
for f in report.md report.json error_vs_time.png; do
  [[ -s bench/$f ]] || { cat bench.log; fail "bench wrote no bench/$f"; }
done

# The installed shader is the one read: break it and the error names the installed file.
echo "this is not GLSL" >>"$data/shaders/filters/trilinear.frag"
set +e
"$exe" render "$data/scenes/default.json" --size 16x12 --filter trilinear -o broken >broken.log 2>&1
rc=$?
set -e
[[ $rc == 2 ]] || { cat broken.log; fail "a broken installed shader gave exit $rc, expected 2"; }
grep -qF "$data/shaders/filters/trilinear.frag" broken.log || { cat broken.log; fail "the error does not name the installed shader"; }
echo "install_relocated: ok ($prefix)"
