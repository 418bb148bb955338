// Compiled without VTK's or ImGui's include paths (views.cmake): the headers every
// panel includes must keep VTK and ImGui out, so a panel pulls in only what it draws.
#include "chromaplan/views/camera_image.hpp"
#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/run_player.hpp"
#include "chromaplan/views/view_data.hpp"
#include "chromaplan/views/workbench.hpp"
