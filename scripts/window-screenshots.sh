#!/usr/bin/env bash
# screenshots/window-1360x860.png, window-1024x700.png and window-800x560.png: the real window
# (eframe under Xvfb, software GL) at the default size, a laptop's and a small one, with fresh
# settings, as a new user first sees it; at 1024 × 700 and 800 × 560 the side panels are folded
# into one with tabs. Needs Xvfb, xdotool and ImageMagick (.ci/install-deps.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --quiet --bin terminator-explorer
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
source .ci/window-lib.sh
XDG_RUNTIME_DIR=$(mktemp -d)
export XDG_RUNTIME_DIR
open_window target/debug/terminator-explorer "$out" :97 7
export DISPLAY=$display
win=$(xdotool search --name terminator-explorer | head -n 1)
for size in 1360x860 1024x700 800x560; do
  w=${size%x*} h=${size#*x}
  xdotool windowsize "$win" "$w" "$h"
  xdotool windowmove "$win" 0 0
  # Off the window's widgets, so no tooltip shows.
  xdotool mousemove $((w + 20)) $((h + 20))
  sleep 3
  import -window root -crop "${w}x${h}+0+0" +repage "screenshots/window-$size.png"
  echo "wrote screenshots/window-$size.png"
done
kill "$app"
