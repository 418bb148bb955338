# core/: algorithms and I/O only. No GL, VTK, ImGui or GLFW may appear here.
#
# One static library per module, in dependency order (a module may use only those above it):
#   util -> world, color -> robot -> sim -> stream -> perception -> localization -> plan -> run -> eval
# Each module's include root holds only chromaplan/<module> (a link to core/<module>). A target sees the
# roots of itself and of the modules it links, so an include that points up the order does not compile.
set(CHROMAPLAN_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include)

function(chromaplan_core_module name)
  cmake_parse_arguments(M "" "" "DEPS;EXTERNAL" ${ARGN})
  set(root ${CHROMAPLAN_INCLUDE_ROOT}/${name})
  file(MAKE_DIRECTORY ${root}/chromaplan)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${name} ${root}/chromaplan/${name} SYMBOLIC)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(chromaplan_${name} STATIC ${sources})
  target_include_directories(chromaplan_${name} PUBLIC ${root})
  list(TRANSFORM M_DEPS PREPEND chromaplan_)
  target_link_libraries(chromaplan_${name} PUBLIC ${M_DEPS} ${M_EXTERNAL} PRIVATE chromaplan_warnings)
endfunction()

chromaplan_core_module(util EXTERNAL Threads::Threads)
target_compile_definitions(chromaplan_util PUBLIC CHROMAPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
chromaplan_core_module(world DEPS util EXTERNAL Eigen3::Eigen nlohmann_json::nlohmann_json)
chromaplan_core_module(color DEPS util EXTERNAL Eigen3::Eigen ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
chromaplan_core_module(robot DEPS world EXTERNAL Eigen3::Eigen)
chromaplan_core_module(sim DEPS robot world util EXTERNAL ${OpenCV_LIBS})
chromaplan_core_module(stream DEPS sim robot world color util)
chromaplan_core_module(perception DEPS robot world color)
chromaplan_core_module(localization DEPS perception stream robot world color)
chromaplan_core_module(plan DEPS localization perception stream robot world color)
chromaplan_core_module(run DEPS plan stream color util)
chromaplan_core_module(eval DEPS run plan localization perception world color util)

# Everything, for the executables and tests.
add_library(chromaplan_core INTERFACE)
target_link_libraries(chromaplan_core INTERFACE chromaplan_eval)
