#!/usr/bin/env bash
# Installs the Debian 12 packages texfilter needs, when any is missing (apt-get; sudo if not root).
set -euo pipefail

PACKAGES=(
  cmake ninja-build g++ pkg-config git
  mesa-vulkan-drivers libvulkan-dev vulkan-tools vulkan-validationlayers
  glslang-dev glslang-tools spirv-tools
  libglfw3-dev libglm-dev libopenimageio-dev openimageio-tools
  libgtest-dev nlohmann-json3-dev libcli11-dev
  xvfb python3 python3-numpy python3-matplotlib
  python3-skimage python3-openimageio python3-jsonschema python3-junitparser fonts-dejavu-core chromium man-db
  clang libclang-rt-14-dev clang-format
)

missing=()
for p in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "texfilter: installing ${missing[*]}" >&2
  SUDO=""
  [[ $(id -u) -eq 0 ]] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
