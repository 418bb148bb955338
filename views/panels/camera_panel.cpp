// Camera panel: the robot's YCbCr frame as RGB (cp::color::ycbcrToBgr) with
// overlays: segmentation by the run's map at that time (alpha), ground-truth
// labels, accepted pixels (candidate mask), the target region projected from the
// world model, the planner's expected and found boxes, and recognised landmarks.
#include <imgui.h>

#include <algorithm>

#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/vtk/vtk_texture_view.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

namespace {
ImU32 col(const Rgb& c, int a = 255) {
  return IM_COL32(c[0], c[1], c[2], a);
}
}  // namespace

void drawCameraPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::Camera), &wb.visible(Panel::Camera))) {
    ImGui::End();
    return;
  }
  CameraOverlayOptions& ov = wb.cameraOverlay();
  bool changed = false;
  changed |= ImGui::Checkbox("Segmentation", &ov.segmentation);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  changed |= ImGui::SliderFloat("alpha", &ov.segmentationAlpha, 0.0f, 1.0f, "%.2f");
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Ground truth", &ov.groundTruth);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Accepted", &ov.accepted);
  ImGui::Checkbox("Expected", &ov.expectedRegion);
  ImGui::SameLine();
  ImGui::Checkbox("Found", &ov.foundRegion);
  ImGui::SameLine();
  ImGui::Checkbox("Objects", &ov.detections);
  if (changed) wb.invalidateCamera();

  const CameraFrameView& cam = wb.runState().camera;
  const unsigned int tex = wb.cameraTexture();
  if (!tex) {
    ImGui::TextDisabled(wb.player().job().running() ? "learning run in progress..."
                                                    : "no frame (run learning or open a log)");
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
  auto P = [&](float x, float y) { return ImVec2(o.x + x * scale, o.y + y * scale); };
  auto rect = [&](const cv::Rect& r, ImU32 c, float th) {
    dl->AddRect(P(static_cast<float>(r.x), static_cast<float>(r.y)),
                P(static_cast<float>(r.x + r.width), static_cast<float>(r.y + r.height)), c, 0.0f, 0, th);
  };
  dl->PushClipRect(o, ImVec2(o.x + size.x, o.y + size.y), true);
  if (ov.detections)
    for (const DetectionBox& d : cam.detections) {
      rect(d.box, col(d.rgb, 230), 1.5f);
      dl->AddText(P(static_cast<float>(d.box.x), static_cast<float>(d.box.y + d.box.height)), col(d.rgb),
                  d.label.c_str());
    }
  if (ov.expectedRegion) {
    if (cam.expectedRegion.size() >= 3) {
      std::vector<ImVec2> pts;
      for (const auto& p : cam.expectedRegion) pts.push_back(P(p.x, p.y));
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(255, 0, 255, 255), ImDrawFlags_Closed, 2.0f);
    }
    if (cam.expectedBox) rect(*cam.expectedBox, IM_COL32(255, 0, 255, 140), 1.0f);
  }
  if (ov.foundRegion && cam.foundRegion)
    rect(*cam.foundRegion, cam.found ? IM_COL32(0, 255, 255, 255) : IM_COL32(255, 140, 0, 255), 2.0f);
  dl->PopClipRect();
  ImGui::TextDisabled("%dx%d  %s", cam.ycbcr.cols, cam.ycbcr.rows, cam.caption.c_str());
  ImGui::End();
}

}  // namespace cp::views
