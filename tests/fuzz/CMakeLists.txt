# libFuzzer targets (CHROMAPLAN_FUZZ=ON, clang only; docs/fuzzing.md).
# Each target links only the core modules its parser lives in. CTest label "fuzz":
#   fuzz.<target>.regression  runs every input in tests/data/fuzz/<target>/ and the seeds once
#   fuzz.<target>.run         fuzzes for CHROMAPLAN_FUZZ_SECONDS (default 20) from the seeds
# New corpus entries and crash artifacts go to the build directory, never the source tree.
set(CHROMAPLAN_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz.<target>.run test fuzzes")

add_custom_target(chromaplan_fuzzers)

# A small .cplog seed, written at build time (the recorded logs hold 100 KB frames).
add_executable(fuzz_make_run_log_seed make_run_log_seed.cpp)
target_link_libraries(fuzz_make_run_log_seed PRIVATE chromaplan_stream chromaplan_warnings)
set(run_log_seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds/fuzz_run_log)
add_custom_command(OUTPUT ${run_log_seed_dir}/small.cplog
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${run_log_seed_dir}
                   COMMAND fuzz_make_run_log_seed ${run_log_seed_dir}/small.cplog
                   DEPENDS fuzz_make_run_log_seed VERBATIM)
add_custom_target(fuzz_run_log_seed DEPENDS ${run_log_seed_dir}/small.cplog)
add_dependencies(chromaplan_fuzzers fuzz_run_log_seed)

function(chromaplan_add_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS;SEEDS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_LIBS} chromaplan_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(chromaplan_fuzzers ${name})

  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(regress ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name})
  set(opts -artifact_prefix=${work}/ -print_final_stats=1 -timeout=60)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    list(APPEND opts -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  file(MAKE_DIRECTORY ${work}/corpus)
  # Seeds: the committed corpus (a target may have none: git keeps no empty folder, and
  # libFuzzer stops on a missing one) and the seeds made at build time.
  set(seeds ${F_SEEDS})
  if(EXISTS ${corpus})
    list(PREPEND seeds ${corpus})
  endif()
  set(inputs ${seeds})
  if(EXISTS ${regress})
    list(PREPEND inputs ${regress})
  endif()
  # -runs=0 executes every input of the given directories once and stops.
  add_test(NAME fuzz.${name}.regression COMMAND ${name} ${opts} -runs=0 ${inputs})
  add_test(NAME fuzz.${name}.run COMMAND ${name} ${opts} -max_total_time=${CHROMAPLAN_FUZZ_SECONDS} ${work}/corpus ${seeds})
  # One target's two tests share its work directory, so they take turns; different targets
  # run side by side (scripts/fuzz.sh --ci runs ctest with one job per core).
  set_tests_properties(fuzz.${name}.regression fuzz.${name}.run PROPERTIES LABELS fuzz RESOURCE_LOCK ${name})
  set_tests_properties(fuzz.${name}.run PROPERTIES TIMEOUT 600)
endfunction()

chromaplan_add_fuzzer(fuzz_world_json LIBS chromaplan_world)
chromaplan_add_fuzzer(fuzz_run_log LIBS chromaplan_stream SEEDS ${run_log_seed_dir})
chromaplan_add_fuzzer(fuzz_cpmap LIBS chromaplan_color)
chromaplan_add_fuzzer(fuzz_col LIBS chromaplan_color)
chromaplan_add_fuzzer(fuzz_cmvision LIBS chromaplan_color)
chromaplan_add_fuzzer(fuzz_stats_json LIBS chromaplan_color)
