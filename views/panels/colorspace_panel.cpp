// Color space panel: YCbCr box, samples colored by label, Gaussians at k sigma.
#include <imgui.h>

#include "panels/panels.hpp"
#include "workbench.hpp"

namespace cp::views {

void drawColorSpacePanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::ColorSpace), &wb.visible(Panel::ColorSpace))) {
    ImGui::End();
    return;
  }
  ColorSpaceView& view = wb.colorSpace();
  float k = static_cast<float>(view.sigma());
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderFloat("k sigma", &k, 0.5f, 4.0f, "%.1f")) view.setSigma(k);
  ImGui::SameLine();
  if (ImGui::Button("Reset view")) view.resetCamera();
  ImGui::SameLine();
  ImGui::TextDisabled("%zu samples", wb.runState().samples.size());
  const ImVec2 o = ImGui::GetCursorScreenPos();
  view.drawImGui(ImGui::GetContentRegionAvail(), true);
  view.drawAxisLabels(o);
  ImGui::End();
}

}  // namespace cp::views
