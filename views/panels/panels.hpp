// One function per ImGui panel; each draws inside its own ImGui window whose
// placement the Workbench has already set. Titles come from panelTitle().
#pragma once

namespace cp::views {
class Workbench;

void drawFieldPanel(Workbench& wb);
void drawCameraPanel(Workbench& wb);
void drawColorSpacePanel(Workbench& wb);
void drawColorsTablePanel(Workbench& wb);
void drawRunControlPanel(Workbench& wb);
void drawWorldEditorPanel(Workbench& wb);
void drawExportPanel(Workbench& wb);

}  // namespace cp::views
