// Color space panel: the 3D YCbCr view (the current frame's pixels colored by their
// label, every learnt Gaussian as ellipsoid shells at 1, 2 and 3 sigma, the camera
// fitted to the data or the whole cube) or one of the 2D projections Cb-Cr, Y-Cb and
// Y-Cr with the map's plane through a slice under the Gaussians' ellipses.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "chromaplan/views/colorspace_plane.hpp"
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
  // Which view: 3D, or a projection.
  if (ImGui::RadioButton("3D", !wb.colorSpacePlane)) wb.colorSpacePlane.reset();
  for (int i = 0; i < kProjectionCount; ++i) {
    const auto p = static_cast<Projection>(i);
    ImGui::SameLine();
    if (ImGui::RadioButton(projectionAxes(p).title, wb.colorSpacePlane == p)) wb.colorSpacePlane = p;
  }
  ImGui::SameLine();
  ImGui::TextDisabled("|");
  for (int k = 1; k <= 3; ++k) {
    ImGui::SameLine();
    bool on = view.shell(k);
    char label[16];
    std::snprintf(label, sizeof label, "%d sigma", k);
    if (ImGui::Checkbox(label, &on)) view.setShell(k, on);
  }
  view.setDataBox(dataBox(wb.runState().gaussians, wb.shownMapBounds()));
  if (ImGui::Button(view.fullCube() ? "Fit to data" : "Full cube")) view.setFullCube(!view.fullCube());
  ImGui::SameLine();
  if (wb.colorSpacePlane) {
    const ProjectionAxes& ax = projectionAxes(*wb.colorSpacePlane);
    char label[32];
    std::snprintf(label, sizeof label, "%s slice", channelName(ax.normal));
    ImGui::SetNextItemWidth(std::max(120.0f, ImGui::GetContentRegionAvail().x * 0.6f));
    ImGui::SliderInt(label, &wb.planeSlice[static_cast<int>(*wb.colorSpacePlane)], 0, 255);
    drawColorSpacePlane(wb, *wb.colorSpacePlane, ImGui::GetContentRegionAvail());
    ImGui::End();
    return;
  }
  if (ImGui::Button("Reset view")) view.resetCamera();
  ImGui::SameLine();
  int learnt = 0;
  for (const auto& g : view.gaussians()) learnt += g.samples > 0;  // the run's, or an opened map's
  ImGui::TextDisabled("%zu samples, %d Gaussians", view.sampleCount(), learnt);
  const ImVec2 o = ImGui::GetCursorScreenPos();
  const bool hovered = view.drawImGui(ImGui::GetContentRegionAvail(), true);
  view.drawOverlay(o, hovered);
  ImGui::End();
}

}  // namespace cp::views
