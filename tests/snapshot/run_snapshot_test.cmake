# Runs one snapshot test (invoked by ctest through `cmake -P`).
# Variables: SNAPSHOT, COMPARE, WORLD, VIEW, SIZE, EXTRA (;-list), BASELINE, OUTDIR, NAME,
#            THRESHOLD, MODE (normal|expect-different|perturb), SOURCE_DIR.
string(REPLACE "|" ";" EXTRA "${EXTRA}")  # extra args arrive "|"-separated
set(actual "${OUTDIR}/${NAME}.actual.png")
set(diff "${OUTDIR}/${NAME}.diff.png")
file(REMOVE "${actual}" "${diff}")
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY
          "${SNAPSHOT}" "${WORLD}" --view ${VIEW} --size ${SIZE} ${EXTRA} --out "${actual}"
  WORKING_DIRECTORY "${SOURCE_DIR}"  # WORLD is relative: the editor shows the same path on every checkout
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chromaplan-snapshot failed (${rc})")
endif()

if("$ENV{CHROMAPLAN_UPDATE_BASELINES}" AND MODE STREQUAL "normal")
  file(COPY_FILE "${actual}" "${BASELINE}")
  message(STATUS "updated baseline ${BASELINE}")
  return()
endif()

set(args "${BASELINE}" "${actual}" --threshold ${THRESHOLD} --diff "${diff}")
if(MODE STREQUAL "expect-different")
  list(APPEND args --expect-different)
elseif(MODE STREQUAL "perturb")
  list(APPEND args --expect-different --perturb-actual 3)
endif()
execute_process(COMMAND "${COMPARE}" ${args} RESULT_VARIABLE rc)
if(rc EQUAL 3)
  message(FATAL_ERROR "no baseline ${BASELINE}. Create it with:\n  ${SOURCE_DIR}/scripts/update-baselines.sh ${NAME}")
elseif(NOT rc EQUAL 0)
  if(MODE STREQUAL "normal")
    message(FATAL_ERROR "snapshot '${NAME}' differs from ${BASELINE}\n"
                        "  actual: ${actual}\n  diff:   ${diff}\n"
                        "If the change is intended, update the baseline with:\n"
                        "  ${SOURCE_DIR}/scripts/update-baselines.sh ${NAME}")
  else()
    message(FATAL_ERROR "negative snapshot test '${NAME}' failed")
  endif()
endif()
