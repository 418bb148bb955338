// Color space panel: YCbCr box, the current frame's pixels colored by their
// label (segmentation with the run's map at that time), and every learnt
// Gaussian as ellipsoid shells at 1, 2 and 3 sigma.
#include <imgui.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>

#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/vtk/colorspace_view.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

void drawColorSpacePanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::ColorSpace), &wb.visible(Panel::ColorSpace))) {
    ImGui::End();
    return;
  }
  ColorSpaceView& view = wb.colorSpace();
  for (int k = 1; k <= 3; ++k) {
    bool on = view.shell(k);
    char label[16];
    std::snprintf(label, sizeof label, "%d sigma", k);
    if (ImGui::Checkbox(label, &on)) view.setShell(k, on);
    ImGui::SameLine();
  }
  if (ImGui::Button("Reset view")) view.resetCamera();
  ImGui::SameLine();
  int learnt = 0;
  for (const auto& g : wb.runState().gaussians) learnt += g.samples > 0;
  ImGui::TextDisabled("%zu samples, %d Gaussians", wb.runState().samples.size(), learnt);
  ImGui::Checkbox("map slice", &wb.showMapSlice);
  if (wb.showMapSlice) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(160);
    ImGui::SliderInt("Y", &wb.mapSliceY, 0, 255);
  }
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  view.drawImGui(avail, true);
  view.drawAxisLabels(o);
  if (wb.showMapSlice) {
    // The color map's Cb x Cr plane at the chosen luma, inset in the corner.
    if (const unsigned int tex = wb.mapSliceTexture(wb.mapSliceY)) {
      const float side = std::max(64.0f, std::min(avail.x, avail.y) * 0.38f);
      const ImVec2 p(o.x + avail.x - side - 4, o.y + avail.y - side - 4);
      ImDrawList* dl = ImGui::GetWindowDrawList();
      dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), p, ImVec2(p.x + side, p.y + side));
      dl->AddRect(p, ImVec2(p.x + side, p.y + side), IM_COL32(200, 200, 200, 255));
      char buf[48];
      std::snprintf(buf, sizeof buf, "map at Y=%d (x Cb, y Cr)", wb.mapSliceY);
      dl->AddText(ImVec2(p.x + 3, p.y + 2), IM_COL32(230, 230, 230, 255), buf);
    }
  }
  ImGui::End();
}

}  // namespace cp::views
