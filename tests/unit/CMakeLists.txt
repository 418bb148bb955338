# Unit tests of the libraries above core that need no display: the world document
# (views/document) and the executables' argument parser (app/common). Built with the
# GUI off too, so the sanitizer preset runs them (label "core").
# One executable (see tests/CMakeLists.txt for why).
add_executable(chromaplan_tests_unit test_world_document.cpp test_edit_history.cpp test_args.cpp
                                     test_file_listing.cpp)
target_link_libraries(chromaplan_tests_unit PRIVATE chromaplan_views_document chromaplan_app_common
                                                    GTest::gtest_main chromaplan_warnings)
target_compile_definitions(chromaplan_tests_unit PRIVATE CHROMAPLAN_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
chromaplan_quick_test_code(chromaplan_tests_unit)
gtest_discover_tests(chromaplan_tests_unit PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
