# app/: thin executables. Each CLI subcommand lives in app/cli/<name>.cpp and registers itself.
# app/common: what all three executables share (the argument parser), as one static library.
add_library(chromaplan_app_common STATIC ${CMAKE_CURRENT_SOURCE_DIR}/common/args.cpp)
target_include_directories(chromaplan_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromaplan_app_common PRIVATE chromaplan_warnings)

file(GLOB CHROMAPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(chromaplan ${CHROMAPLAN_CLI_SOURCES})
target_include_directories(chromaplan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromaplan PRIVATE chromaplan_app_common chromaplan_core chromaplan_warnings)

if(CHROMAPLAN_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
