find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file. tests/core -> label "core", tests/slow -> label "slow",
# tests/views (GUI-free view libraries, no display) -> label "core" so the sanitizer preset runs them.
# Extra arguments: libraries to link besides chromaplan_core.
function(chromaplan_add_gtest_dir dir label)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE chromaplan_core ${ARGN} GTest::gtest_main chromaplan_warnings)
    target_compile_definitions(${name} PRIVATE CHROMAPLAN_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                                               CHROMAPLAN_CLI="$<TARGET_FILE:chromaplan>")
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endforeach()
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
