find_package(GTest REQUIRED)
include(GoogleTest)

# -Og for a test target's own files in Release/RelWithDebInfo builds (see below). Appended, so it
# wins over CMAKE_CXX_FLAGS_RELEASE's -O3; the sanitizer preset's -O1 is left as it is.
function(chromaplan_quick_test_code target)
  if(NOT CHROMAPLAN_SANITIZE AND NOT CHROMAPLAN_FUZZ)
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-Og>)
  endif()
endfunction()

# One executable per test directory: tests/core -> chromaplan_tests_core (label "core"),
# tests/slow -> label "slow", tests/views (GUI-free view libraries, no display) -> label "core" so
# the sanitizer preset runs them. One executable rather than one per file because linking (and,
# under ASan, gtest's test discovery) of ~60 executables was a third of CI's build time; ctest
# still runs every test in its own process.
# Test code is compiled at -Og in optimised builds: the libraries under test keep -O3, the test
# files (gtest and nlohmann-json templates) compile in half the time, and they do no heavy work.
# Extra arguments: libraries to link besides chromaplan_core.
function(chromaplan_add_gtest_dir dir label)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.cpp)
  set(name chromaplan_tests_${dir})
  add_executable(${name} ${test_sources})
  target_link_libraries(${name} PRIVATE chromaplan_core ${ARGN} GTest::gtest_main chromaplan_warnings)
  target_compile_definitions(${name} PRIVATE CHROMAPLAN_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                                             CHROMAPLAN_CLI="$<TARGET_FILE:chromaplan>")
  chromaplan_quick_test_code(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 120)
endfunction()

chromaplan_add_gtest_dir(core core)
# The sanitizer preset runs only the core label, so it need not build the slow sweeps.
option(CHROMAPLAN_BUILD_SLOW_TESTS "Build the tests labelled slow (tests/slow)" ON)
if(CHROMAPLAN_BUILD_SLOW_TESTS)
  chromaplan_add_gtest_dir(slow slow)
endif()
add_subdirectory(layering)
add_subdirectory(unit)  # tests on views/document and app/common (no display)
chromaplan_add_gtest_dir(views core chromaplan_views_run)

if(CHROMAPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()
if(CHROMAPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
if(CHROMAPLAN_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/snapshot/CMakeLists.txt)
  add_subdirectory(snapshot)
endif()
