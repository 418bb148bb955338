// Camera panel: the robot's YCbCr frame as RGB with overlays (segmentation with
// alpha, ground-truth labels, expected region from the world model, found box).
#include <imgui.h>

#include <algorithm>

#include "panels/panels.hpp"
#include "workbench.hpp"

namespace cp::views {

void drawCameraPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::Camera), &wb.visible(Panel::Camera))) {
    ImGui::End();
    return;
  }
  CameraOverlayOptions& ov = wb.cameraOverlay();
  bool changed = false;
  changed |= ImGui::Checkbox("Segmentation", &ov.segmentation);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  changed |= ImGui::SliderFloat("alpha", &ov.segmentationAlpha, 0.0f, 1.0f, "%.2f");
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Ground truth", &ov.groundTruth);
  ImGui::Checkbox("Expected region", &ov.expectedRegion);
  ImGui::SameLine();
  ImGui::Checkbox("Found region", &ov.foundRegion);
  if (changed) wb.invalidateCamera();

  const CameraFrameView& cam = wb.runState().camera;
  const unsigned int tex = wb.cameraTexture();
  if (!tex) {
    ImGui::TextDisabled("no frame");
    ImGui::End();
    return;
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float textH = ImGui::GetTextLineHeightWithSpacing();
  const float scale = std::max(0.1f, std::min(avail.x / cam.ycbcr.cols, (avail.y - textH) / cam.ycbcr.rows));
  const ImVec2 size(cam.ycbcr.cols * scale, cam.ycbcr.rows * scale);
  const ImVec2 o = ImGui::GetCursorScreenPos();
  imageOpaque(tex, size, false);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(o, ImVec2(o.x + size.x, o.y + size.y), true);
  if (ov.expectedRegion && cam.expectedRegion) {
    ImVec2 pts[4];
    for (int i = 0; i < 4; ++i)
      pts[i] = ImVec2(o.x + static_cast<float>((*cam.expectedRegion)[i].x()) * scale,
                      o.y + static_cast<float>((*cam.expectedRegion)[i].y()) * scale);
    dl->AddPolyline(pts, 4, IM_COL32(255, 0, 255, 255), ImDrawFlags_Closed, 2.0f);
  }
  if (ov.foundRegion && cam.foundRegion) {
    const cv::Rect& r = *cam.foundRegion;
    dl->AddRect(ImVec2(o.x + r.x * scale, o.y + r.y * scale),
                ImVec2(o.x + (r.x + r.width) * scale, o.y + (r.y + r.height) * scale), IM_COL32(0, 255, 255, 255),
                0.0f, 0, 2.0f);
  }
  dl->PopClipRect();
  ImGui::TextDisabled("%dx%d  %s", cam.ycbcr.cols, cam.ycbcr.rows, cam.caption.c_str());
  ImGui::End();
}

}  // namespace cp::views
