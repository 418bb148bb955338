# Runs chromaplan-gui under Xvfb and drives it with real X key and mouse events from xdotool
# (tests/snapshot/xdotool_driver.sh; invoked by ctest through `cmake -P`).
# Variables: GUI, SCRIPT_IN (@OUTDIR@/@SOURCE_DIR@/@NAME@ substituted), OUTDIR, SOURCE_DIR, NAME, DRIVER.
# Without xdotool the test is reported as skipped (SKIP_REGULAR_EXPRESSION), never as passed.
find_program(XDOTOOL xdotool)
if(NOT XDOTOOL)
  message("SKIP: xdotool is not installed (Debian package xdotool, scripts/install-deps.sh): "
          "real X key events cannot be sent")
  return()
endif()
set(script "${OUTDIR}/${NAME}.script")
configure_file("${SCRIPT_IN}" "${script}" @ONLY)
set(rc_file "${OUTDIR}/${NAME}.exit-code")
execute_process(
  COMMAND xvfb-run -a -s "-screen 0 1600x900x24"
          sh "${DRIVER}" "${GUI}" "${script}" "${OUTDIR}/${NAME}.step" "${rc_file}" --size 1280x720
  RESULT_VARIABLE xvfb_rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT EXISTS "${rc_file}")
  message(FATAL_ERROR "chromaplan-gui did not run under xvfb-run (xvfb-run exited with ${xvfb_rc})")
endif()
file(STRINGS "${rc_file}" rc LIMIT_COUNT 1)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chromaplan-gui exited with ${rc}")
endif()
# Ctrl+Q ends the script's run: the script fails if the app is still there after it.
if(NOT out MATCHES "xdotool_driver: key ctrl\\+q")
  message(FATAL_ERROR "the script never asked for Ctrl+Q")
endif()
