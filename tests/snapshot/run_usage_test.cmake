# Runs one GUI executable with arguments and checks its exit code and message
# (invoked by ctest through `cmake -P`). No display: the arguments are checked
# before any window or GL context is created.
# Variables: EXE, ARGS ("|"-separated), EXPECT_RC, MATCH (regex over stdout + stderr).
string(REPLACE "|" ";" ARGS "${ARGS}")
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY "${EXE}" ${ARGS}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_RC}")
endif()
if(NOT "${out}${err}" MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match '${MATCH}'")
endif()
