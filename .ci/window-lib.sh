# Shared by the window scripts: `open_window BINARY OUT_DIR DISPLAY WAIT` starts a virtual X
# display (killed on exit) and the app on it with fresh settings, and waits WAIT seconds. It
# sets $display, $app (the app's pid) and $data (its settings folder); the app's output goes to
# OUT_DIR/app.log.
open_window() {
  local bin=$1 out=$2
  display=$3
  mkdir -p "$out"
  Xvfb "$display" -screen 0 1400x900x24 -nolisten tcp >"$out/xvfb.log" 2>&1 &
  xvfb=$!
  trap 'kill $xvfb 2>/dev/null || true' EXIT
  for _ in $(seq 50); do xdpyinfo -display "$display" >/dev/null 2>&1 && break; sleep 0.1; done
  data=$(mktemp -d)
  DISPLAY=$display XDG_DATA_HOME=$data "$bin" >"$out/app.log" 2>&1 &
  app=$!
  sleep "$4"
}
