# views.install: `cmake --install` into a fresh prefix, then the installed executables run
# from a directory outside the source tree. Invoked by ctest through `cmake -P`.
# Variables: BUILD_DIR, OUTDIR, BINDIR, DATADIR (GNUInstallDirs' relative bin/ and share/).
set(prefix "${OUTDIR}/prefix")
file(REMOVE_RECURSE "${OUTDIR}")
file(MAKE_DIRECTORY "${OUTDIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
set(bin "${prefix}/${BINDIR}")
set(data "${prefix}/${DATADIR}/chromaplan")
foreach(f "${bin}/chromaplan" "${bin}/chromaplan-gui" "${bin}/chromaplan-snapshot" "${data}/worlds/default.json"
          "${data}/assets/icons/chromaplan-32.png" "${data}/assets/layout/default.ini"
          "${data}/assets/samples/hulks-spl/README.md")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# The CLI's `snapshot` execs the installed chromaplan-snapshot next to it.
execute_process(COMMAND "${bin}/chromaplan" snapshot "${data}/worlds/default.json" --view field --size 320x240
                        --no-run --out "${OUTDIR}/installed_field.png"
                WORKING_DIRECTORY "${OUTDIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUTDIR}/installed_field.png")
  message(FATAL_ERROR "installed chromaplan snapshot failed (${rc}): ${out}${err}")
endif()

# The installed GUI, with no world given: the installed default world, data directory,
# UI font and window icon.
find_program(XVFB_RUN xvfb-run REQUIRED)
file(WRITE "${OUTDIR}/installed.script"
     "expect-data-dir ${data}\nexpect-world default\nexpect-ui-font DejaVuSans.ttf\nexpect-window-icon\nframes 3\nquit\n")
set(rc_file "${OUTDIR}/gui.exit-code")
execute_process(
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x900x24"
          sh -c "\"$0\" \"$@\"; echo $? > \"${rc_file}\"" "${bin}/chromaplan-gui" --no-run --no-ini
          --script "${OUTDIR}/installed.script"
  WORKING_DIRECTORY "${OUTDIR}" OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT EXISTS "${rc_file}")
  message(FATAL_ERROR "the installed chromaplan-gui did not run under xvfb-run")
endif()
file(STRINGS "${rc_file}" rc LIMIT_COUNT 1)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed chromaplan-gui exited with ${rc}")
endif()
if(err MATCHES "built-in layout")
  message(FATAL_ERROR "the installed chromaplan-gui did not read its default layout")
endif()
