#include "chromaplan/views/colorspace_plane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"
#include "chromaplan/views/vtk/colorspace_view.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

void drawColorLegend(ImDrawList* dl, ImVec2 topRight, const std::vector<GaussianDisplay>& gaussians) {
  if (gaussians.empty()) return;
  const float line = ImGui::GetTextLineHeight(), sw = line * 0.8f, pad = 4;
  std::vector<std::string> rows;
  float wide = 0;
  for (const GaussianDisplay& g : gaussians) {
    rows.push_back(g.name + (g.samples <= 0 ? " (not learnt)" : (g.valid ? "" : " (not valid)")));
    wide = std::max(wide, ImGui::CalcTextSize(rows.back().c_str()).x);
  }
  const float w = pad * 3 + sw + wide, h = pad * 2 + line * static_cast<float>(rows.size());
  const ImVec2 o(topRight.x - w, topRight.y);
  dl->AddRectFilled(o, ImVec2(o.x + w, o.y + h), IM_COL32(16, 16, 20, 200), 3);
  for (size_t i = 0; i < gaussians.size(); ++i) {
    const GaussianDisplay& g = gaussians[i];
    const float y = o.y + pad + line * static_cast<float>(i);
    const ImU32 fill = IM_COL32(g.rgb[0], g.rgb[1], g.rgb[2], g.samples > 0 ? 255 : 90);
    const ImVec2 s(o.x + pad, y + (line - sw) / 2);
    dl->AddRectFilled(s, ImVec2(s.x + sw, s.y + sw), fill);
    dl->AddRect(s, ImVec2(s.x + sw, s.y + sw), IM_COL32(200, 200, 200, 255));
    dl->AddText(ImVec2(s.x + sw + pad, y), g.samples > 0 ? IM_COL32(230, 230, 230, 255) : IM_COL32(140, 140, 140, 255),
                rows[i].c_str());
  }
}

void drawColorSpacePlane(Workbench& wb, Projection p, ImVec2 size) {
  const ProjectionAxes& ax = projectionAxes(p);
  const int slice = std::clamp(wb.planeSlice[static_cast<int>(p)], 0, 255);
  const float line = ImGui::GetTextLineHeight();
  // Room for the tick values and axis names left of and below the square plot.
  const float left = ImGui::CalcTextSize("255").x + line + 10, bottom = 2 * line + 8, top = line + 6, right = 8;
  const float side = std::max(32.0f, std::min(size.x - left - right, size.y - top - bottom));
  const ImVec2 cursor = ImGui::GetCursorScreenPos();
  const ImVec2 o(cursor.x + left, cursor.y + top);  // plot's top-left: across 0, up 256
  ImGui::InvisibleButton("##plane", ImVec2(std::max(size.x, 8.0f), std::max(size.y, 8.0f)));
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 end(o.x + side, o.y + side);
  // The 3D view's box: the data's part of the plane, or all of it ("Full cube"); the
  // learnt Gaussians are small against the whole 0..255 square.
  const ColorSpaceView& view = wb.colorSpace();
  const std::vector<GaussianDisplay>& gaussians = wb.runState().gaussians;
  const color::ChannelBox& box = view.shownBox();                                     // the panel has set the data box
  auto farEdge = [](int hi) { return hi == 255 ? 256.0 : static_cast<double>(hi); };  // the last cell's far edge
  const double a0 = box.lo[ax.across], a1 = farEdge(box.hi[ax.across]);
  const double u0 = box.lo[ax.up], u1 = farEdge(box.hi[ax.up]);
  auto toScreen = [&](double across, double up) {
    return ImVec2(o.x + static_cast<float>((across - a0) / (a1 - a0) * side),
                  o.y + static_cast<float>((1 - (up - u0) / (u1 - u0)) * side));
  };
  // The texture's row 0 is the highest value of `up`.
  if (const unsigned int tex = wb.mapSliceTexture(p, slice))
    dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), o, end,
                 ImVec2(static_cast<float>(a0 / 256), static_cast<float>(1 - u1 / 256)),
                 ImVec2(static_cast<float>(a1 / 256), static_cast<float>(1 - u0 / 256)));
  else
    dl->AddRectFilled(o, end, IM_COL32(28, 28, 28, 255));
  dl->AddRect(o, end, IM_COL32(170, 170, 175, 255));
  char title[64];
  std::snprintf(title, sizeof title, "%s plane at %s = %d", ax.title, channelName(ax.normal), slice);
  dl->AddText(ImVec2(o.x, cursor.y + 2), IM_COL32(230, 230, 230, 255), title);

  // Ticks and their values every 32 on both axes; the axis names past them.
  const ImU32 tickCol = IM_COL32(190, 190, 195, 255);
  for (int t : ticks(box.lo[ax.across], box.hi[ax.across])) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%d", t);
    const ImVec2 ts = ImGui::CalcTextSize(buf);
    const ImVec2 bx = toScreen(t, u0);
    dl->AddLine(bx, ImVec2(bx.x, bx.y + 4), tickCol);
    dl->AddText(ImVec2(std::min(bx.x - ts.x / 2, end.x - ts.x), bx.y + 5), tickCol, buf);
  }
  for (int t : ticks(box.lo[ax.up], box.hi[ax.up])) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%d", t);
    const ImVec2 ts = ImGui::CalcTextSize(buf);
    const ImVec2 ly = toScreen(a0, t);
    dl->AddLine(ly, ImVec2(ly.x - 4, ly.y), tickCol);
    dl->AddText(ImVec2(ly.x - 6 - ts.x, std::max(ly.y - ts.y / 2, o.y - ts.y / 2)), tickCol, buf);
  }
  const char* xName = channelName(ax.across);
  dl->AddText(ImVec2(o.x + side / 2 - ImGui::CalcTextSize(xName).x / 2, end.y + line + 6), IM_COL32(240, 240, 240, 255),
              xName);
  dl->AddText(ImVec2(cursor.x + 2, o.y + side / 2 - line / 2), IM_COL32(240, 240, 240, 255), channelName(ax.up));

  // The Gaussians' ellipses: a dark line under the colored one, so an ellipse stays
  // visible over map cells of its own color. Fainter further out; a cross at the mean.
  dl->PushClipRect(o, end, true);
  for (size_t gi = 0; gi < gaussians.size(); ++gi) {
    const GaussianDisplay& g = gaussians[gi];
    if (g.samples <= 0) continue;
    // A selected color (ColorSpaceView::highlight) keeps its ellipses; the others fade.
    const bool faded = view.highlight() != -1 && view.highlight() != static_cast<int>(gi);
    const Eigen::Vector3d mean(g.mean[0], g.mean[1], g.mean[2]);
    for (int k = 1; k <= 3; ++k) {
      if (!view.shell(k)) continue;
      std::vector<ImVec2> pts;
      for (const Eigen::Vector2d& q : projectedEllipse(mean, covarianceOf(g), p, k))
        pts.push_back(toScreen(q.x(), q.y()));
      const int alpha = (g.valid ? 255 - 60 * (k - 1) : 110) / (faded ? 4 : 1);
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(0, 0, 0, alpha), ImDrawFlags_Closed, 2.5f);
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(g.rgb[0], g.rgb[1], g.rgb[2], alpha),
                      ImDrawFlags_Closed, 1.2f);
    }
    const ImVec2 c = toScreen(mean[ax.across], mean[ax.up]);
    for (const auto& [col, width] :
         {std::pair{IM_COL32(0, 0, 0, 255), 3.5f}, std::pair{IM_COL32(255, 255, 255, 255), 1.5f}}) {
      dl->AddLine(ImVec2(c.x - 4, c.y), ImVec2(c.x + 5, c.y), col, width);
      dl->AddLine(ImVec2(c.x, c.y - 4), ImVec2(c.x, c.y + 5), col, width);
    }
  }
  dl->PopClipRect();
  drawColorLegend(dl, ImVec2(cursor.x + size.x - 4, cursor.y + top), gaussians);

  if (!hovered) return;
  const ImVec2 m = ImGui::GetIO().MousePos;
  if (m.x < o.x || m.y < o.y || m.x >= end.x || m.y >= end.y) return;
  const int across = std::clamp(static_cast<int>(a0 + (m.x - o.x) / side * (a1 - a0)), 0, 255);
  const int up = std::clamp(static_cast<int>(u0 + (1 - (m.y - o.y) / side) * (u1 - u0)), 0, 255);
  const std::array<int, 3> v = planePoint(p, across, up, slice);
  const color::ColorMap* map = wb.shownMap();
  const auto set = wb.currentModels();
  const color::Label l =
      map ? map->lookup(static_cast<uint8_t>(v[0]), static_cast<uint8_t>(v[1]), static_cast<uint8_t>(v[2])) : 0;
  const bool named = set && l > 0 && l <= set->size();
  ImGui::SetTooltip("Y %d  Cb %d  Cr %d\nmap: %s", v[0], v[1], v[2], named ? set->at(l).name.c_str() : "unknown");
}

}  // namespace cp::views
