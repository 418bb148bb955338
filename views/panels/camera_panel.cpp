// Camera panel: the robot's YCbCr frame as RGB (cp::color::ycbcrToBgr) with
// overlays: segmentation by the run's map at that time (alpha), ground-truth
// labels, accepted pixels (candidate mask), the target region projected from the
// world model, the planner's expected and found boxes, and recognised landmarks.
// The pixel inspector (issue 11): hovering shows the pixel's Y, Cb, Cr, its label
// and its Mahalanobis distance (sigma) to each color below the image, with a
// crosshair on it; a click or a dragged box selects
// pixels, which "Add to" / "Remove from map" turn into a map correction (undoable).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"
#include "chromaplan/views/run/pixel_inspector.hpp"

#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/panels/text_fit.hpp"
#include "chromaplan/views/vtk/vtk_texture_view.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

namespace {
ImU32 col(const Rgb& c, int a = 255) {
  return IM_COL32(c[0], c[1], c[2], a);
}

std::string labelName(const color::ColorModelSet* set, color::Label l) {
  return l && set && l <= set->size() ? set->at(l).name : "(unknown)";
}

// One swatch and name per overlay that is switched on, in the colors the overlays use.
void drawOverlayLegend(const CameraOverlayOptions& ov) {
  struct Item {
    bool on;
    ImU32 color;
    const char* name;
  };
  const Item items[] = {{ov.accepted, IM_COL32(0, 255, 255, 180), "accepted"},
                        {ov.expectedRegion, IM_COL32(255, 0, 255, 255), "expected"},
                        {ov.foundRegion, IM_COL32(0, 255, 255, 255), "found"},
                        {ov.foundRegion, IM_COL32(255, 140, 0, 255), "found, rejected"},
                        {true, IM_COL32(255, 255, 0, 255), "selection"}};
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float h = ImGui::GetTextLineHeight();
  bool first = true;
  for (const Item& it : items) {
    if (!it.on) continue;
    if (!first) sameLineIfFits(h + 2 + ImGui::CalcTextSize(it.name).x);
    first = false;
    const ImVec2 p = ImGui::GetCursorScreenPos();
    dl->AddRect(ImVec2(p.x + 1, p.y + 2), ImVec2(p.x + h - 3, p.y + h - 2), it.color, 0.0f, 0, 2.0f);
    ImGui::Dummy(ImVec2(h, h));
    ImGui::SameLine(0, 2);
    ImGui::TextDisabled("%s", it.name);
  }
}

// Between kept images the panel shows the latest earlier one, with the overlays of the
// frame it was taken at: say so on the image, so it is never read as the current frame.
void drawImageFrameMark(Workbench& wb, const CameraFrameView& cam, ImDrawList* dl, ImVec2 o, ImVec2 size) {
  if (!wb.timeline() || cam.imageFrame < 0 || cam.imageFrame == wb.frame()) return;
  // The longest wording that fits the image's width.
  char buf[96];
  std::snprintf(buf, sizeof buf, "image from frame %d (%d frames earlier)", cam.imageFrame,
                wb.frame() - cam.imageFrame);
  if (ImGui::CalcTextSize(buf).x + 6 > size.x) std::snprintf(buf, sizeof buf, "image of frame %d", cam.imageFrame);
  if (ImGui::CalcTextSize(buf).x + 6 > size.x) std::snprintf(buf, sizeof buf, "f%d", cam.imageFrame);
  const ImVec2 ts = ImGui::CalcTextSize(buf);
  const float pad = 3;
  dl->AddRectFilled(o, ImVec2(o.x + std::min(size.x, ts.x + 2 * pad), o.y + ts.y + 2 * pad), IM_COL32(0, 0, 0, 170));
  dl->AddText(ImVec2(o.x + pad, o.y + pad), IM_COL32(255, 200, 60, 255), buf);
}

// Click / drag selection and hover over the image at `o` drawn `scale` times its size.
void track(Workbench& wb, const cv::Mat& img, ImVec2 o, float scale, ImVec2 size) {
  static std::optional<cv::Point> dragStart;
  ImGui::SetCursorScreenPos(o);
  ImGui::InvisibleButton("##inspector", size);
  const ImVec2 m = ImGui::GetIO().MousePos;
  const int px = static_cast<int>(std::floor((m.x - o.x) / scale)),
            py = static_cast<int>(std::floor((m.y - o.y) / scale));
  const cv::Point p(std::clamp(px, 0, img.cols - 1), std::clamp(py, 0, img.rows - 1));
  if (ImGui::IsItemActivated()) dragStart = p;
  if (dragStart && ImGui::IsItemActive()) {
    wb.pixelSelection = cv::Rect(std::min(p.x, dragStart->x), std::min(p.y, dragStart->y),
                                 std::abs(p.x - dragStart->x) + 1, std::abs(p.y - dragStart->y) + 1);
  } else {
    dragStart.reset();
  }
  if (ImGui::IsItemHovered()) wb.inspectedPixel = p;
}

// The inspected pixel's values, label and distances (one wrapped line each).
void drawReadout(Workbench& wb, const cv::Mat& img) {
  const color::ColorMap* map = wb.shownMap();
  const auto set = wb.currentModels();
  PixelInfo info;
  if (!wb.inspectedPixel || !map || !set ||
      !inspectPixel(img, wb.inspectedPixel->x, wb.inspectedPixel->y, *map, *set, info)) {
    ImGui::TextDisabled("hover the image to inspect a pixel");
    return;
  }
  ImGui::Text("pixel %d,%d  Y %d  Cb %d  Cr %d  label: %s", wb.inspectedPixel->x, wb.inspectedPixel->y, info.y, info.cb,
              info.cr, labelName(set.get(), info.label).c_str());
  std::string d = "Mahalanobis:";
  char buf[64];
  for (size_t k = 0; k < info.distance.size(); ++k) {
    const std::string& name = set->at(static_cast<color::Label>(k + 1)).name;
    if (info.distance[k] < 0)
      std::snprintf(buf, sizeof buf, "  %s -", name.c_str());
    else
      std::snprintf(buf, sizeof buf, "  %s %.2f", name.c_str(), info.distance[k]);
    d += buf;
  }
  ImGui::TextWrapped("%s", d.c_str());
}

// The selection's actions: add its pixels to a color, or remove them from the map.
void drawCorrectionControls(Workbench& wb) {
  const auto set = wb.currentModels();
  if (!set) return;
  static int target = 1;
  target = std::clamp(target, 1, std::max<int>(1, static_cast<int>(set->size())));
  const bool sel = wb.pixelSelection.has_value();
  if (sel)
    ImGui::Text("selected %dx%d at %d,%d", wb.pixelSelection->width, wb.pixelSelection->height, wb.pixelSelection->x,
                wb.pixelSelection->y);
  else
    ImGui::TextDisabled("click or drag on the image to select pixels");
  sameLineIfFits(110);
  ImGui::BeginDisabled(!sel || set->size() == 0);
  ImGui::SetNextItemWidth(110);
  if (set->size() > 0 && ImGui::BeginCombo("##target", set->at(static_cast<color::Label>(target)).name.c_str())) {
    for (size_t k = 1; k <= set->size(); ++k)
      if (ImGui::Selectable(set->at(static_cast<color::Label>(k)).name.c_str(), static_cast<int>(k) == target))
        target = static_cast<int>(k);
    ImGui::EndCombo();
  }
  sameLineIfFits(buttonWidth("Add to color"));
  if (ImGui::Button("Add to color")) wb.correctPixels(*wb.pixelSelection, target);
  sameLineIfFits(buttonWidth("Remove from map"));
  if (ImGui::Button("Remove from map")) wb.correctPixels(*wb.pixelSelection, 0);
  ImGui::EndDisabled();
  char count[48];
  std::snprintf(count, sizeof count, "%zu corrections", wb.correctionCount());
  sameLineIfFits(ImGui::CalcTextSize(count).x);
  ImGui::TextDisabled("%s", count);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("map corrections: Edit > Undo (Ctrl+Z) takes the last one back");
}
}  // namespace

void drawCameraPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::Camera), &wb.visible(Panel::Camera))) {
    ImGui::End();
    return;
  }
  CameraOverlayOptions& ov = wb.cameraOverlay();
  bool changed = false;
  // The toggles flow onto more lines in a narrow panel instead of being cut off.
  changed |= ImGui::Checkbox("Segmentation", &ov.segmentation);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  changed |= ImGui::SliderFloat("alpha", &ov.segmentationAlpha, 0.0f, 1.0f, "%.2f");
  sameLineIfFits(checkboxWidth("Ground truth"));
  changed |= ImGui::Checkbox("Ground truth", &ov.groundTruth);
  sameLineIfFits(checkboxWidth("Accepted"));
  changed |= ImGui::Checkbox("Accepted", &ov.accepted);
  sameLineIfFits(checkboxWidth("fill"));
  changed |= ImGui::Checkbox("fill", &ov.acceptedFill);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("fill the accepted pixels instead of outlining them");
  sameLineIfFits(checkboxWidth("Expected"));
  ImGui::Checkbox("Expected", &ov.expectedRegion);
  sameLineIfFits(checkboxWidth("Found"));
  ImGui::Checkbox("Found", &ov.foundRegion);
  sameLineIfFits(checkboxWidth("Objects"));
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
  const float textH = 5 * ImGui::GetFrameHeightWithSpacing();
  // Fit the image above the text, but never below its native size while the panel is wide
  // enough: in a short panel the text scrolls instead (at 1280x720 the tiled Camera panel
  // showed the 208x160 frame as a 68x52 thumbnail nobody could read).
  const float fit = std::min(avail.x / cam.ycbcr.cols, (avail.y - textH) / cam.ycbcr.rows);
  const float scale = std::max({0.1f, fit, std::min(1.0f, avail.x / cam.ycbcr.cols)});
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
  if (wb.pixelSelection) rect(*wb.pixelSelection, IM_COL32(255, 255, 0, 255), 1.5f);
  if (wb.inspectedPixel) {  // a crosshair around the inspected pixel
    const ImVec2 c = P(wb.inspectedPixel->x + 0.5f, wb.inspectedPixel->y + 0.5f);
    const float r = std::max(4.0f, scale * 1.5f);
    dl->AddLine(ImVec2(c.x - 2 * r, c.y), ImVec2(c.x - r, c.y), IM_COL32(255, 255, 255, 230), 1.5f);
    dl->AddLine(ImVec2(c.x + r, c.y), ImVec2(c.x + 2 * r, c.y), IM_COL32(255, 255, 255, 230), 1.5f);
    dl->AddLine(ImVec2(c.x, c.y - 2 * r), ImVec2(c.x, c.y - r), IM_COL32(255, 255, 255, 230), 1.5f);
    dl->AddLine(ImVec2(c.x, c.y + r), ImVec2(c.x, c.y + 2 * r), IM_COL32(255, 255, 255, 230), 1.5f);
  }
  drawImageFrameMark(wb, cam, dl, o, size);
  dl->PopClipRect();
  track(wb, cam.ycbcr, o, scale, size);
  ImGui::TextDisabled("%dx%d  %s", cam.ycbcr.cols, cam.ycbcr.rows, cam.caption.c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", cam.caption.c_str());
  drawOverlayLegend(ov);
  drawReadout(wb, cam.ycbcr);
  drawCorrectionControls(wb);
  ImGui::End();
}

}  // namespace cp::views
