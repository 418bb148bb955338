# Unit tests of the libraries above core that need no display: the world document
# (views/document) and the executables' argument parser (app/common). Built with the
# GUI off too, so the sanitizer preset runs them (label "core").
function(chromaplan_add_unit_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main chromaplan_warnings)
  target_compile_definitions(${name} PRIVATE CHROMAPLAN_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
endfunction()

chromaplan_add_unit_test(test_world_document chromaplan_views_document)
chromaplan_add_unit_test(test_edit_history chromaplan_views_document)
chromaplan_add_unit_test(test_args chromaplan_app_common)
chromaplan_add_unit_test(test_file_listing chromaplan_views_document)
