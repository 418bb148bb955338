# The core module order is enforced by the build (core/CMakeLists.txt). These tests prove it: a source that
# links chromaplan_world and includes a plan header must fail to compile because that header is not visible,
# while the same source including its own module's header compiles. The probes are not built by default;
# each test builds one with the project's own build tool.
add_library(layering_allowed OBJECT EXCLUDE_FROM_ALL world_includes_world.cpp)
target_link_libraries(layering_allowed PRIVATE chromaplan_world)
add_library(layering_violation OBJECT EXCLUDE_FROM_ALL world_includes_plan.cpp)
target_link_libraries(layering_violation PRIVATE chromaplan_world)

add_test(NAME layering.LowerModuleSeesItsOwnHeaders
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_allowed)
add_test(NAME layering.LowerModuleCannotIncludeAHigherOne
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_violation)
# Passes only if the compiler stopped at the forbidden include (not for any other reason):
# GCC says "chromaplan/plan/planner.hpp: No such file", clang "'chromaplan/plan/planner.hpp' file not found".
set_tests_properties(layering.LowerModuleCannotIncludeAHigherOne PROPERTIES
  PASS_REGULAR_EXPRESSION "chromaplan/plan/planner.hpp(: No such file|' file not found)")
set_tests_properties(layering.LowerModuleSeesItsOwnHeaders layering.LowerModuleCannotIncludeAHigherOne PROPERTIES
  LABELS core RESOURCE_LOCK chromaplan_build_tree)
