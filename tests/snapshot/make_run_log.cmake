# Fixture for the replay snapshot tests: `chromaplan learn worlds/default.json --seed 1`
# into OUT (its run.cplog is what the LOG snapshot tests replay). A color that is
# not learnt (exit 1) still leaves a complete log, so only a missing log fails.
execute_process(
  COMMAND "${CHROMAPLAN}" learn worlds/default.json --seed 1 --out "${OUT}" --force --quiet
  WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc)
if(NOT EXISTS "${OUT}/run.cplog")
  message(FATAL_ERROR "chromaplan learn (exit ${rc}) wrote no ${OUT}/run.cplog")
endif()
message(STATUS "run log ${OUT}/run.cplog (chromaplan learn exit ${rc})")
