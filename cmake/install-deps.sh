#!/usr/bin/env bash
# Installs exactly the Debian 12 (bookworm) packages Nimbus needs to build, test and run.
# Idempotent: prints nothing and touches nothing when every package is already present.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build pkg-config
  # Vulkan: loader + headers, the lavapipe CPU driver, validation layers, shader compiler and validator
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers glslc spirv-tools
  # SPIR-V reflection at build time: the render graph checks passes against their shaders
  spirv-cross
  # libraries named by the design card, plus the helpers that save hand-written code
  libglm-dev libglfw3-dev libimgui-dev libopenexr-dev libstb-dev zlib1g-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev
  # a display for the windowed tests
  xvfb xauth
  # the scene-loader fuzzer: clang (bookworm's default, 14) and its runtimes, which hold libFuzzer
  # (-fsanitize=fuzzer) and the sanitizers it runs with
  clang libclang-rt-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
