#!/usr/bin/env bash
# Trying it as a user: drives the real window on a virtual X display through the README's main
# interactions (the three views and their shortcuts, wheel zoom, drags on the heatmap and the
# sphere, every bottom tab, the technique shortcut, help, the export dialog and the tour)
# and saves a screenshot after each, for a person to look at. It fails if the window dies,
# panics or does not close cleanly on Ctrl+Q; what the pictures show is for the eye.
# Usage: .ci/try-as-user.sh BINARY OUT_DIR
set -euo pipefail
bin=$1
out=$2
# shellcheck source=.ci/window-lib.sh
source "$(dirname "$0")/window-lib.sh"
open_window "$bin" "$out" ":${TRY_DISPLAY:-96}" "${TRY_WAIT:-6}"
x() { DISPLAY=$display xdotool "$@"; }
alive() {
  if ! kill -0 $app 2>/dev/null; then
    echo "try: the window died after: $1"; cat "$out/app.log"; exit 1
  fi
}
step=0
shot() {
  step=$((step + 1))
  sleep "${2:-1}"
  alive "$1"
  DISPLAY=$display import -window root "$out/$(printf %02d $step)-$1.png"
  echo "try: $1"
}
# No window manager runs on the virtual display: give the window the keyboard focus.
win=$(x search --name terminator-explorer | head -n 1)
x windowfocus "$win"
shot start
# Views, by shortcut.
x key --clearmodifiers ctrl+2 && shot figure-1
x key --clearmodifiers ctrl+3 && shot compare
x key --clearmodifiers ctrl+1 && shot single
# The heatmap: wheel zoom, drag to pan, double-click to reset, a click to pin.
x mousemove 640 300 click 4 click 4 click 4 && shot zoomed
x mousemove 640 300 mousedown 1 mousemove 560 360 mouseup 1 && shot panned
x mousemove 640 300 click --repeat 2 --delay 80 1 && shot reset
x mousemove 640 300 click 4 click 4 && x key --clearmodifiers Home && shot home
x mousemove 700 250 click 1 && shot pinned
# The next technique, and back.
x key --clearmodifiers ctrl+t && shot next-technique
x key --clearmodifiers ctrl+shift+t
# Drag the sphere to move the light.
x mousemove 1130 190 mousedown 1 mousemove 1060 160 mouseup 1 && shot light-dragged 2
# Every bottom tab (their labels sit on one line under the heatmap).
for tab in 350:cross-section 445:spheres 523:metrics 622:framework 727:expression; do
  x mousemove "${tab%%:*}" 609 click 1 && shot "tab-${tab#*:}"
done
x mousemove 350 609 click 1
# Help and the export dialog, each closed again.
x key --clearmodifiers F1 && shot help
x key --clearmodifiers Escape
x key --clearmodifiers ctrl+e && shot export-dialog
x key --clearmodifiers Escape
# The tour of the talk: start it, a step on, and Esc gives the settings back.
x key --clearmodifiers F2 && shot tour-start
x key --clearmodifiers Escape && shot tour-left
x mousemove 640 300
shot end
x key --clearmodifiers ctrl+q
for _ in $(seq 100); do kill -0 $app 2>/dev/null || break; sleep 0.1; done
if kill -0 $app 2>/dev/null; then echo "try: the app did not close on Ctrl+Q"; kill $app; exit 1; fi
wait $app && rc=0 || rc=$?
if [ "$rc" -ne 0 ]; then echo "try: the app exited with $rc:"; cat "$out/app.log"; exit 1; fi
if grep -qi panic "$out/app.log"; then echo "try: panic in the log:"; cat "$out/app.log"; exit 1; fi
echo "try: $step screenshots in $out; the window survived every step and closed cleanly"
