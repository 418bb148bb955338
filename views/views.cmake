# views/: VTK scenes and ImGui panels that draw core state (issue 5).
#
# Libraries:
#   chromaplan_views         VTK views rendered into textures + ImGui panels + the Workbench
#                            (on chromaplan_views_document and chromaplan_views_run, views/CMakeLists.txt).
#                            Backend-agnostic: it only needs *a* current GL context.
#   chromaplan_views_glfw    RenderContext on a GLFW window (real display, normal libGL).
#   chromaplan_views_osmesa  RenderContext on an OSMesa buffer (no X server).
# The glX symbol overrides that make VTK's GLEW work under OSMesa are NOT here:
# they live in app/gui/osmesa_glx_overrides.cpp, compiled only into chromaplan-snapshot.

# Debian's VTK 9.1 is built with MPI: MPI (C) has to be found before VTK.
find_package(MPI COMPONENTS C REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonMath CommonTransforms
  FiltersSources FiltersCore
  RenderingCore RenderingOpenGL2
  IOImage ImagingCore
  TestingRendering)
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
find_package(glfw3 3.3 REQUIRED)
find_package(X11 REQUIRED)  # the GLFW context reads its window back (RenderContext::readWindow)
find_package(Freetype REQUIRED)

find_path(CHROMAPLAN_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(CHROMAPLAN_IMGUI_LIBRARY imgui REQUIRED)
# imgui.pc: "Requires: stb" - Debian builds ImGui against the shared libstb.
find_library(CHROMAPLAN_STB_LIBRARY stb REQUIRED)
find_path(CHROMAPLAN_OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(CHROMAPLAN_OSMESA_LIBRARY OSMesa REQUIRED)

# Debian's libimgui.a: core + all backends (+ imgui_freetype). Only the objects we
# reference are pulled in, so the headless binary never pulls the GLFW backend.
add_library(chromaplan_imgui INTERFACE)
target_include_directories(chromaplan_imgui SYSTEM INTERFACE ${CHROMAPLAN_IMGUI_INCLUDE_DIR})
target_link_libraries(chromaplan_imgui INTERFACE ${CHROMAPLAN_IMGUI_LIBRARY} ${CHROMAPLAN_STB_LIBRARY} Freetype::Freetype m)

file(GLOB CHROMAPLAN_VIEWS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_LIST_DIR}/*.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk/*.cpp
  ${CMAKE_CURRENT_LIST_DIR}/panels/*.cpp
  ${CMAKE_CURRENT_LIST_DIR}/backend/render_context.cpp)
add_library(chromaplan_views STATIC ${CHROMAPLAN_VIEWS_SOURCES})

# UI font: DejaVu Sans from Debian's fonts-dejavu-core (scripts/install-deps.sh), found
# now and used where it is. It is not copied into assets/fonts or the install: Debian
# keeps one packaged copy of each font so that fixes reach every program (lintian flags
# a bundled duplicate), and a copied TTF would be a second, unpatched one. Missing: ImGui's bitmap font, said here
# and on stderr at start (views/imgui_session.cpp).
find_file(CHROMAPLAN_UI_FONT DejaVuSans.ttf
  PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/TTF /usr/share/fonts/dejavu
  DOC "TrueType UI font of the GUI (empty: ImGui's built-in bitmap font)")
if(CHROMAPLAN_UI_FONT)
  message(STATUS "GUI font: ${CHROMAPLAN_UI_FONT}")
else()
  set(CHROMAPLAN_UI_FONT "")
  message(WARNING "DejaVuSans.ttf not found (apt-get install fonts-dejavu-core): the GUI falls back to "
                  "ImGui's bitmap font, which is blurry when scaled")
endif()
# Data lookup (views/asset_paths.cpp): an installed binary finds <prefix>/share/chromaplan
# from its own bin/ directory; one in the build tree uses the source tree
# (CHROMAPLAN_SOURCE_DIR, defined by chromaplan_util).
include(GNUInstallDirs)
file(RELATIVE_PATH CHROMAPLAN_BIN_TO_DATA /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_DATADIR}/chromaplan)
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/asset_paths.cpp PROPERTIES COMPILE_DEFINITIONS
  "CHROMAPLAN_UI_FONT=\"${CHROMAPLAN_UI_FONT}\";CHROMAPLAN_BIN_TO_DATA=\"${CHROMAPLAN_BIN_TO_DATA}\"")
target_link_libraries(chromaplan_views
  PUBLIC chromaplan_views_document chromaplan_views_run chromaplan_core chromaplan_imgui ${VTK_LIBRARIES}
  PRIVATE chromaplan_warnings)
vtk_module_autoinit(TARGETS chromaplan_views MODULES ${VTK_LIBRARIES})

# The headers panels share (workbench.hpp, panels.hpp, view_data.hpp, ...) must not
# include VTK or ImGui: this object library compiles them without those include paths.
add_library(chromaplan_views_shared_headers OBJECT ${CMAKE_CURRENT_LIST_DIR}/check/shared_headers.cpp)
target_include_directories(chromaplan_views_shared_headers PRIVATE ${CMAKE_BINARY_DIR}/include/views)
target_link_libraries(chromaplan_views_shared_headers PRIVATE chromaplan_views_document chromaplan_core
                                                              chromaplan_warnings)

add_library(chromaplan_views_glfw STATIC ${CMAKE_CURRENT_LIST_DIR}/backend/glfw_context.cpp)
target_link_libraries(chromaplan_views_glfw
  PUBLIC chromaplan_views glfw OpenGL::GL
  PRIVATE X11::X11 chromaplan_warnings)

add_library(chromaplan_views_osmesa STATIC ${CMAKE_CURRENT_LIST_DIR}/backend/osmesa_context.cpp)
target_include_directories(chromaplan_views_osmesa PRIVATE ${CHROMAPLAN_OSMESA_INCLUDE_DIR})
# libOSMesa first: its gl* entry points must win over libGL's in the headless binary.
target_link_libraries(chromaplan_views_osmesa
  PUBLIC ${CHROMAPLAN_OSMESA_LIBRARY} chromaplan_views
  PRIVATE chromaplan_warnings)
