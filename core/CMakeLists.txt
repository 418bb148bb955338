# core/: algorithms and I/O only. No GL, VTK, ImGui or GLFW may appear here.
file(GLOB_RECURSE CHROMAPLAN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(chromaplan_core STATIC ${CHROMAPLAN_CORE_SOURCES})
target_include_directories(chromaplan_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chromaplan_core
  PUBLIC Eigen3::Eigen ${OpenCV_LIBS} nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE chromaplan_warnings)
target_compile_definitions(chromaplan_core PUBLIC CHROMAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
