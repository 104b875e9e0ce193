#!/usr/bin/env bash
# Runs a GUI test binary on a real X server: its own Xvfb on a free display (Xvfb picks it:
# -displayfd), the openbox window manager, a fresh HOME; stops both when done. Usage:
#   run_x11.sh TEST_BINARY [ARGS...]
# The exit status is the test's (a crash of the program under test is a failure).
set -euo pipefail
bin="$1"; shift
for tool in Xvfb openbox xdotool; do
  command -v "$tool" >/dev/null || { echo "run_x11: $tool is missing (installer/setup.sh installs it)" >&2; exit 1; }
done
work="$(mktemp -d)"
xvfb_pid=""; wm_pid=""
cleanup() {
  [ -n "$wm_pid" ] && kill "$wm_pid" 2>/dev/null || true
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
Xvfb -displayfd 3 -screen 0 1600x1000x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
xvfb_pid=$!
for _ in $(seq 100); do [ -s "$work/display" ] && break; sleep 0.1; done
[ -s "$work/display" ] || { echo "run_x11: Xvfb did not start" >&2; cat "$work/xvfb.log" >&2; exit 1; }
export DISPLAY=":$(head -n1 "$work/display")"
export HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" XDG_RUNTIME_DIR="$work/run"
mkdir -p "$HOME" "$XDG_CONFIG_HOME" "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
export QT_QPA_PLATFORM=xcb
openbox >"$work/openbox.log" 2>&1 &
wm_pid=$!
# Wait until the window manager owns the screen (it sets _NET_SUPPORTING_WM_CHECK).
if command -v xprop >/dev/null; then
  for _ in $(seq 100); do
    xprop -root _NET_SUPPORTING_WM_CHECK 2>/dev/null | grep -q window && break
    sleep 0.1
  done
else
  sleep 1
fi
echo "run_x11: $bin on DISPLAY=$DISPLAY with openbox"
set +e
"$bin" "$@"
rc=$?
set -e
if [ $rc -ge 128 ]; then echo "run_x11: the test died with signal $((rc - 128))" >&2; fi
exit $rc
