#!/usr/bin/env bash
# Opens the real app in a real window on a virtual X display, takes a screenshot, checks that a
# heatmap was drawn, then closes the window with Ctrl+Q and checks that the process exited
# cleanly and saved its settings.
# Usage: .ci/smoke-window.sh BINARY OUT_DIR
set -euo pipefail
bin=$1
out=$2
# shellcheck source=.ci/window-lib.sh
source "$(dirname "$0")/window-lib.sh"
open_window "$bin" "$out" ":${SMOKE_DISPLAY:-97}" "${SMOKE_WAIT:-6}"
if ! kill -0 $app 2>/dev/null; then
  echo "smoke: the app exited early:"; cat "$out/app.log"; exit 1
fi
DISPLAY=$display import -window root "$out/window.png"
# Viridis's top colour (253, 231, 37) fills the lit part of the default DreamWorks heatmap.
lit=$(convert "$out/window.png" -fill black +opaque 'rgb(253,231,37)' -fill white -opaque 'rgb(253,231,37)' \
  -colorspace gray -format '%[fx:round(mean*w*h)]' info:)
echo "smoke: $lit heatmap pixels of G = 1 on screen"
if [ "$lit" -lt 20000 ]; then echo "smoke: no heatmap drawn"; exit 1; fi
# No window manager runs on the virtual display, so give the window the keyboard focus first.
win=$(DISPLAY=$display xdotool search --name terminator-explorer | head -n 1)
DISPLAY=$display xdotool windowfocus "$win"
sleep 0.5
DISPLAY=$display xdotool key --clearmodifiers ctrl+q
for _ in $(seq 100); do kill -0 $app 2>/dev/null || break; sleep 0.1; done
if kill -0 $app 2>/dev/null; then echo "smoke: the app did not close on Ctrl+Q"; kill $app; exit 1; fi
wait $app && rc=0 || rc=$?
if [ "$rc" -ne 0 ]; then echo "smoke: the app exited with $rc:"; cat "$out/app.log"; exit 1; fi
if grep -qi panic "$out/app.log"; then echo "smoke: panic in the log:"; cat "$out/app.log"; exit 1; fi
if ! grep -rqs "terminator-explorer/settings" "$data"; then echo "smoke: settings were not saved"; ls -R "$data"; exit 1; fi
echo "smoke: window opened, drew a heatmap, closed cleanly and saved its settings"
