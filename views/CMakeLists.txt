# views/: what the GUI draws. The GUI-free part is built always (so the sanitizer
# preset, which turns the GUI off, builds and tests it); VTK scenes, ImGui panels
# and the Workbench only with CHROMAPLAN_BUILD_GUI (views.cmake).
#
#   chromaplan_views_run  plain view data, RecordedRun (the run timeline of live runs and
#                         replays), the background run job and the camera stream. Needs
#                         only core: no VTK, ImGui, GLFW or GL.

# Included as "chromaplan/views/...": the root holds one link, chromaplan/views -> views/.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/include/views/chromaplan)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/include/views/chromaplan/views SYMBOLIC)

file(GLOB CHROMAPLAN_VIEWS_RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/run/*.cpp)
add_library(chromaplan_views_run STATIC ${CHROMAPLAN_VIEWS_RUN_SOURCES})
target_include_directories(chromaplan_views_run PUBLIC ${CMAKE_BINARY_DIR}/include/views)
target_link_libraries(chromaplan_views_run PUBLIC chromaplan_core PRIVATE chromaplan_warnings)

# views/: what the GUI draws.
#
# Always built (no GL, VTK, ImGui or GLFW, so the sanitizer preset with the GUI off
# builds and tests it too):
#   chromaplan_views_document  the world being edited (document/): WorldDocument + EditHistory,
#                              the map corrections painted in the GUI (MapEditor), and what the
#                              file dialog lists (file_listing).
#                              Its include root holds only chromaplan/views/document, so it
#                              cannot include the GUI side.
# With CHROMAPLAN_BUILD_GUI: the VTK views, ImGui panels and the Workbench (views.cmake).
set(CHROMAPLAN_VIEWS_DOCUMENT_ROOT ${CMAKE_BINARY_DIR}/include/views_document)
file(MAKE_DIRECTORY ${CHROMAPLAN_VIEWS_DOCUMENT_ROOT}/chromaplan/views)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/document ${CHROMAPLAN_VIEWS_DOCUMENT_ROOT}/chromaplan/views/document
     SYMBOLIC)
add_library(chromaplan_views_document STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/document/world_document.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/document/edit_history.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/document/map_editor.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/document/file_listing.cpp)
target_include_directories(chromaplan_views_document PUBLIC ${CHROMAPLAN_VIEWS_DOCUMENT_ROOT})
target_link_libraries(chromaplan_views_document PUBLIC chromaplan_world chromaplan_color PRIVATE chromaplan_warnings)

if(CHROMAPLAN_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/views.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/views.cmake)
endif()
