#!/usr/bin/env bash
# Installs the Debian packages flowcave needs. Idempotent: when every package is already
# present it returns at once without touching apt.
#   scripts/install-deps.sh           build + test dependencies
#   scripts/install-deps.sh --peers   also the peer tools used by bench/peers (python3-vtk9)
# OpenGL comes from Mesa: EGL (surfaceless or device platform) with llvmpipe where there is no
# GPU, so rendering and its tests work on every machine; windows through GLFW, tested under
# Xvfb.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libglm-dev nlohmann-json3-dev libcli11-dev libpugixml-dev zlib1g-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libepoxy-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libopenexr-dev libglfw3-dev
  libopenmpi-dev openmpi-bin liblz4-dev libhidapi-dev libimgui-dev
  libfreetype-dev fonts-dejavu-core
  xvfb xauth procps python3 netcat-openbsd
)
if [[ "${1:-}" == "--peers" ]]; then
  packages+=(python3-vtk9 python3-numpy)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
