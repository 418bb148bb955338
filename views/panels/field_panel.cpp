// Field 3D panel: the Field3D VTK view as an image, a toolbar and object dragging
// in the top-down view (undoable); over the image a legend of the markers drawn, the
// labels of an unknown start's pose modes while bootstrapping and, while hovered, the
// field x/y in metres under the cursor.
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/vtk/field3d_view.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

namespace {

ImU32 col(const Rgb& c, int a = 255) {
  return IM_COL32(c[0], c[1], c[2], a);
}

// The legend in the image's bottom-left corner: a symbol per marker style and its name.
void drawLegend(const Field3DView& view, ImVec2 o, ImVec2 size) {
  using S = Field3DView::LegendEntry::Style;
  const auto entries = view.legend();
  const float lh = ImGui::GetTextLineHeight(), sym = lh * 1.2f, pad = 4;
  float w = 0;
  for (const auto& e : entries) w = std::max(w, ImGui::CalcTextSize(e.label.c_str()).x);
  const float boxW = sym + 6 + w + 2 * pad, boxH = entries.size() * lh + 2 * pad;
  if (boxW > size.x * 0.6f || boxH > size.y * 0.8f) return;  // too small a view: the image first
  const ImVec2 b0(o.x + 6, o.y + size.y - 6 - boxH);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(b0, ImVec2(b0.x + boxW, b0.y + boxH), IM_COL32(15, 15, 20, 190), 3.0f);
  for (size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const float y = b0.y + pad + i * lh, x = b0.x + pad, cy = y + lh / 2;
    const ImU32 c = col(e.rgb);
    const ImVec2 tip(x + sym, cy), l0(x, cy - lh * 0.35f), l1(x, cy + lh * 0.35f);
    switch (e.style) {
      case S::Solid:
        dl->AddTriangleFilled(l0, tip, l1, c);
        break;
      case S::Outline:
        dl->AddTriangle(l0, tip, l1, c, 1.5f);
        break;
      case S::Box:
        dl->AddRect(ImVec2(x + 1, cy - lh * 0.35f), ImVec2(x + sym - 1, cy + lh * 0.35f), c, 0.0f, 0, 1.5f);
        break;
      case S::Line:
        dl->AddLine(ImVec2(x, cy), ImVec2(x + sym, cy), c, 2.0f);
        break;
      case S::Dots:
        for (int k = 0; k < 3; ++k) dl->AddCircleFilled(ImVec2(x + sym * (0.15f + 0.35f * k), cy), 1.6f, c);
        break;
      case S::Grid: {  // a square of 2x2 cells
        const float g = lh * 0.8f, y0 = cy - g / 2;
        for (int k = 0; k < 3; ++k) {
          const float f = g * k / 2;
          dl->AddLine(ImVec2(x + f, y0), ImVec2(x + f, y0 + g), c);
          dl->AddLine(ImVec2(x, y0 + f), ImVec2(x + g, y0 + f), c);
        }
        break;
      }
    }
    dl->AddText(ImVec2(x + sym + 6, y), IM_COL32(225, 225, 225, 255), e.label.c_str());
  }
}

// The field point under the mouse, in the image's top-right corner.
void drawCursorReadout(const Field3DView& view, ImVec2 o, ImVec2 size) {
  const ImVec2 m = ImGui::GetIO().MousePos;
  const auto g = view.groundAt(ImVec2(m.x - o.x, m.y - o.y));
  char buf[64];
  if (g)
    std::snprintf(buf, sizeof buf, "x %+.2f m  y %+.2f m", g->x(), g->y());
  else
    std::snprintf(buf, sizeof buf, "off the ground");
  const ImVec2 ts = ImGui::CalcTextSize(buf);
  const ImVec2 p(o.x + size.x - ts.x - 10, o.y + 6);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(ImVec2(p.x - 4, p.y - 2), ImVec2(p.x + ts.x + 4, p.y + ts.y + 2), IM_COL32(15, 15, 20, 190), 3.0f);
  dl->AddText(p, IM_COL32(235, 235, 235, 255), buf);
}

// An unknown start's pose modes while bootstrapping: each one's label above its marker.
void drawModeLabels(const Field3DView& view, ImVec2 o) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (const auto& l : view.modeLabels()) {
    const ImVec2 ts = ImGui::CalcTextSize(l.text.c_str());
    const ImVec2 p(o.x + l.at.x - ts.x / 2, o.y + l.at.y - ts.y - 4);
    dl->AddRectFilled(ImVec2(p.x - 3, p.y - 1), ImVec2(p.x + ts.x + 3, p.y + ts.y + 1), IM_COL32(15, 15, 20, 200),
                      3.0f);
    dl->AddText(p, col(l.rgb), l.text.c_str());
  }
}

}  // namespace

void drawFieldPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::Field), &wb.visible(Panel::Field))) {
    ImGui::End();
    return;
  }
  Field3DView& view = wb.field();
  bool td = view.topDown();
  if (ImGui::Checkbox("Top-down (T)", &td)) view.setTopDown(td);
  ImGui::SameLine();
  if (ImGui::Button("Reset camera")) view.resetCamera();
  ImGui::SameLine();
  bool grid = view.gridVisible();
  if (ImGui::Checkbox("Grid", &grid)) view.setGridVisible(grid);
  ImGui::SameLine();
  ImGui::Checkbox("Legend", &wb.showFieldLegend);
  ImGui::SameLine();
  WorldDocument& doc = wb.document();
  if (!doc.violatingObjects().empty())
    ImGui::TextColored(ImVec4(1, 0.3f, 0.3f, 1), "%zu constraint violation(s)", doc.violations().size());
  else
    ImGui::TextDisabled(td ? "drag objects to move them" : "drag: orbit, right: pan, wheel: zoom");
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const bool hovered = view.drawImGui(avail, true);
  const ImVec2 shown(std::max(avail.x, 8.0f), std::max(avail.y, 8.0f));  // as drawImGui sizes it
  drawModeLabels(view, origin);
  if (wb.showFieldLegend) drawLegend(view, origin, shown);
  if (hovered) drawCursorReadout(view, origin, shown);

  static World before;  // world at drag start (one drag at a time)
  if (auto d = view.takeDrag()) {
    World& w = doc.mutableWorld();
    if (d->object >= 0 && d->object < static_cast<int>(w.objects.size())) {
      if (d->phase == Field3DView::Drag::Phase::Begin) {
        before = w;
        doc.select(d->object);
      }
      w.objects[d->object].pose.x = d->world.x();
      w.objects[d->object].pose.y = d->world.y();
      doc.worldChanged();
      if (d->phase == Field3DView::Drag::Phase::End) {
        World after = w;
        w = before;
        doc.edit("drag " + after.objects[d->object].id, [&](World& x) { x = after; });
      }
    }
  }
  ImGui::End();
}

}  // namespace cp::views
