#!/usr/bin/env bash
# Copies the acquired (photographed) textures the scene gallery uses from Debian's python3-skimage
# package (skimage/data: CC0 or public-domain photographs) into scenes/textures/, which git
# ignores: no third-party image is committed and nothing is downloaded. tools/deps.sh installs
# the package; setup.sh and test.sh run this script. Files already up to date are left alone.
set -euo pipefail
cd "$(dirname "$0")/.."

# skimage/data files the gallery uses (scenes/README.md lists their scenes and licences).
IMAGES=(brick.png grass.png gravel.png chelsea.png)

# Locate the package's data folder without importing skimage (Debian's python3, not a pyenv one).
data=$(/usr/bin/python3 -c 'import importlib.util, os; s = importlib.util.find_spec("skimage"); print(os.path.join(s.submodule_search_locations[0], "data")) if s else None' 2>/dev/null || true)
if [[ -z "$data" || "$data" == None || ! -d "$data" ]]; then
  echo "texfilter: skimage's data folder was not found; install it with: apt-get install python3-skimage" >&2
  exit 2
fi
mkdir -p scenes/textures
for image in "${IMAGES[@]}"; do
  if [[ ! -f "$data/$image" ]]; then
    echo "texfilter: $data/$image is missing from python3-skimage" >&2
    exit 2
  fi
  if ! cmp -s "$data/$image" "scenes/textures/$image"; then
    cp "$data/$image" "scenes/textures/.$image.partial"
    mv -f "scenes/textures/.$image.partial" "scenes/textures/$image"
  fi
done
echo "texfilter: gallery textures are in $(pwd)/scenes/textures/ (${IMAGES[*]})"
