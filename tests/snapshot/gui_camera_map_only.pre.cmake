# A color map of only white and green (the first two colors of the fixture run's
# colors.json), so that the colors listed can only have come from the map: the default
# world has ten.
file(READ "${OUTDIR}/run_default/colors.json" json)
string(JSON n LENGTH "${json}" colors)
math(EXPR extra "${n} - 1")
foreach(i RANGE ${extra} 2 -1)
  string(JSON json REMOVE "${json}" colors ${i})
endforeach()
file(WRITE "${OUTDIR}/${NAME}.json" "${json}")
execute_process(COMMAND "${CHROMAPLAN}" import "${OUTDIR}/${NAME}.json" --format json --out "${OUTDIR}/${NAME}.cpmap"
                        --force RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "chromaplan import failed (${rc}): ${out}${err}")
endif()
