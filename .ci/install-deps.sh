#!/usr/bin/env bash
# System packages the tests need, from Debian's registry: a virtual X display and the tools to
# drive and screenshot it (window smoke test), the X/GL libraries eframe opens at run time, and
# Mesa's software Vulkan driver for egui_kittest's headless wgpu snapshots, and glslang to
# validate the GLSL snippets, poppler and librsvg to read back the PDF and SVG figures, and
# Chromium for the browser checks (driven by Playwright from .ci/browser, no browser download).
set -euo pipefail
packages=(
  xvfb x11-utils xdotool imagemagick
  libx11-6 libxcursor1 libxrandr2 libxi6 libxkbcommon0 libxkbcommon-x11-0
  libgl1 libegl1 libegl-mesa0 libgl1-mesa-dri
  mesa-vulkan-drivers libvulkan1
  glslang-tools
  poppler-utils librsvg2-bin
  chromium
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
