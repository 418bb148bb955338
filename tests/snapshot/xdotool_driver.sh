#!/bin/sh
# Runs inside xvfb-run (tests/snapshot/run_gui_test.cmake, CHECK xdotool):
#   xdotool_driver.sh GUI SCRIPT STEP_FILE RC_FILE [more chromaplan-gui arguments...]
# starts chromaplan-gui with --script SCRIPT and performs each action the script signals in
# STEP_FILE ("N key CHORD" or "N click X Y", script command `signal` / `signal-menu`) with
# real X events: xdotool sends them through XTEST, as a keyboard and mouse would, not through
# GLFW's callbacks as the script's own `key` and `click` do. The GUI's exit code goes to RC_FILE.
gui=$1 script=$2 step=$3 rcfile=$4
shift 4
rm -f "$step" "$rcfile"
"$gui" --script "$script" "$@" &
pid=$!
wid=$(timeout 60 xdotool search --sync --onlyvisible --name '^chromaplan workbench$' | head -n 1)
if [ -z "$wid" ]; then
  echo "xdotool_driver: no visible 'chromaplan workbench' window" >&2
  kill "$pid"
  wait "$pid"
  echo 1 >"$rcfile"
  exit 1
fi
# Xvfb runs no window manager (so no _NET_ACTIVE_WINDOW for `windowactivate`): give the
# window the input focus directly, as a window manager would on a click.
xdotool windowfocus --sync "$wid"
echo "xdotool_driver: window $wid focused"
last=0
while kill -0 "$pid" 2>/dev/null; do
  if [ -f "$step" ]; then
    # shellcheck disable=SC2046
    set -- $(cat "$step")
    if [ "$#" -ge 2 ] && [ "$1" != "$last" ]; then
      last=$1
      shift
      echo "xdotool_driver: $*"
      case "$1" in
        key) xdotool key --delay 0 "$2" ;;
        click) xdotool mousemove --window "$wid" "$2" "$3" && sleep 0.3 && xdotool click 1 ;;
        *) echo "xdotool_driver: unknown action '$1'" >&2 ;;
      esac
    fi
  fi
  sleep 0.05
done
wait "$pid"
echo $? >"$rcfile"
