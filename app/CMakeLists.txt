# app/: thin executables. Each CLI subcommand lives in app/cli/<name>.cpp and registers itself.
file(GLOB CHROMAPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(chromaplan ${CHROMAPLAN_CLI_SOURCES})
target_include_directories(chromaplan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromaplan PRIVATE chromaplan_core chromaplan_warnings)

if(CHROMAPLAN_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
