# app/gui: the two GUI executables (issue 5). Both draw the same views::Workbench.
#
# chromaplan-gui       windowed: GLFW + ImGui (OpenGL2 renderer) + VTK, normal libGL.
# chromaplan-snapshot  headless: OSMesa, no X server. It alone compiles
#                      osmesa_glx_overrides.cpp and links libOSMesa ahead of libGL.

add_executable(chromaplan-gui gui_main.cpp script.cpp frame_benchmark.cpp)
target_link_libraries(chromaplan-gui PRIVATE chromaplan_app_common chromaplan_views_glfw chromaplan_views chromaplan_warnings)

add_executable(chromaplan-snapshot snapshot_main.cpp osmesa_glx_overrides.cpp)
target_include_directories(chromaplan-snapshot PRIVATE ${CHROMAPLAN_OSMESA_INCLUDE_DIR})
# Order matters: libOSMesa first so its gl* entry points are found before libGL's.
target_link_libraries(chromaplan-snapshot PRIVATE
  ${CHROMAPLAN_OSMESA_LIBRARY} chromaplan_views_osmesa chromaplan_views chromaplan_app_common chromaplan_warnings)
# Export the glX* overrides from the executable so libGLEW (loaded by VTK) binds to them.
set_target_properties(chromaplan-snapshot PROPERTIES ENABLE_EXPORTS ON)
# The default world, worlds named by logs, the font, icon and layout: views/asset_paths.hpp.
