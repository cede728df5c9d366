#!/usr/bin/env bash
# The layer rule on #include lines: a file in src/<layer>/ may include its own layer and those to
# its left in core <- vk <- scene <- texture <- render <- filters <- eval <- reload <- view <- cli
# (src/CMakeLists.txt links them in that order; prebuild/ is the shader compiler's program on vk,
# decoder/ the image decoder's program on texture's decoding library).
# Prints every upward include and fails if there is one. Usage: layer_order_test.sh [SOURCE_DIR]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
layers=(core vk scene texture render filters eval reload view cli)
declare -A rank
for i in "${!layers[@]}"; do rank[${layers[$i]}]=$i; done
rank[prebuild]=${rank[vk]}
rank[decoder]=${rank[texture]}
bad=0
for folder in src/*/; do
  layer=$(basename "$folder")
  if [[ -z ${rank[$layer]:-} ]]; then
    echo "layer_order: src/$layer/ is not a layer; add it to tests/layer_order_test.sh and src/CMakeLists.txt" >&2
    bad=1
    continue
  fi
  while IFS=: read -r file line text; do
    used=$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"([a-z_]+)\/.*/\1/' <<<"$text")
    [[ -n ${rank[$used]:-} ]] || continue
    if ((rank[$used] > rank[$layer])); then
      echo "layer_order: $file:$line: $layer includes $used, a layer above it: ${text}" >&2
      bad=1
    fi
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"[a-z_]+/' "$folder" --include='*.h' --include='*.cpp' || true)
done
exit $bad
