#!/usr/bin/env bash
# First command of README: install what is missing, build, render the default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
tools/gallery_textures.sh
./build/texfilter render scenes/default.json -o out
echo "texfilter: images of scenes/default.json are in $(pwd)/out/"
