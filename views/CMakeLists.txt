# views/: VTK scenes and ImGui panels that draw core state. Filled in by the GUI issue.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/views.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/views.cmake)
endif()
