// Export panel. STUB: the color-map exporters (.col, CMVision colors.txt, ...) are
// being written in core/color; this panel only lists what will be offered.
#include <imgui.h>

#include "panels/panels.hpp"
#include "workbench.hpp"

namespace cp::views {

void drawExportPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::Export), &wb.visible(Panel::Export))) {
    ImGui::End();
    return;
  }
  ImGui::TextDisabled("Color-map export: waiting for core/color (stub)");
  ImGui::BeginDisabled();
  ImGui::Button("UT Austin .col");
  ImGui::SameLine();
  ImGui::Button("CMVision colors.txt");
  ImGui::EndDisabled();
  ImGui::End();
}

}  // namespace cp::views
