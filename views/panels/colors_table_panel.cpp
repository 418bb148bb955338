// Colors panel: per schedule color the Gaussian at the current frame (mean,
// sigma, pixel count), validity and turn outcome, and a plot of the pixels
// learnt per color over the run (axes in pixels and seconds, a legend of the colors)
// with a marker at the current time. Clicking a
// row selects that color workbench-wide (Workbench::selectColor). Above the table:
// how many map corrections (issue 11) the shown map carries.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/panels/text_fit.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

namespace {

// A round step for about `target` ticks over [0, span]: 1, 2 or 5 times a power of ten.
double niceStep(double span, int target) {
  const double raw = std::max(span / std::max(target, 1), 1e-9);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

// 1, 10, 100, 1k, 10k, 100k, 1M.
std::string countLabel(double v) {
  char buf[16];
  if (v >= 1e6)
    std::snprintf(buf, sizeof buf, "%gM", v / 1e6);
  else if (v >= 1e3)
    std::snprintf(buf, sizeof buf, "%gk", v / 1e3);
  else
    std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Pixels in each schedule color's Gaussian over robot time: log y axis (pixels) with a
// tick per decade, x axis in seconds, a legend of the colors (the active one bold), and
// the current time as a white line.
void drawProgressPlot(Workbench& wb, float height) {
  const RunTimeline* t = wb.timeline();
  if (!t || !t->progressSeries() || !t->progressTimes() || t->progressTimes()->empty()) return;
  const auto& series = *t->progressSeries();
  const auto& times = *t->progressTimes();
  const auto& prog = wb.runState().progress;
  // Log scale: the carpet's green has ~50x the pixels of a beacon band.
  float maxV = 1;
  for (const auto& s : series)
    for (float v : s) maxV = std::max(maxV, v);
  const float logMax = std::log10(1.0f + maxV);
  const float tmax = std::max(times.back(), 1e-3f);
  const ImVec2 size(ImGui::GetContentRegionAvail().x, height);
  const float lh = ImGui::GetTextLineHeight();
  const float left = ImGui::CalcTextSize("100k").x + 8, bottom = lh + 4, right = 8;
  // Legend: the title, then a swatch and the name per series, flowing onto more lines
  // above the plot as the width needs.
  const char* title = "pixels (log)";
  struct Item {
    ImVec2 at;
    size_t c;
  };
  std::vector<Item> legend;
  float lx = 4 + ImGui::CalcTextSize(title).x + 10, ly = 2;
  for (size_t c = 0; c < series.size() && c < prog.size(); ++c) {
    const float w = lh + ImGui::CalcTextSize(prog[c].name.c_str()).x + 10;
    if (lx + w > size.x - right && lx > 4) {
      lx = 4;
      ly += lh;
    }
    legend.push_back({ImVec2(lx, ly), c});
    lx += w;
  }
  const float top = ly + lh + 6;
  if (size.x < left + right + 20 || size.y < top + bottom + 20) return;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##progress", size);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImU32 axis = IM_COL32(170, 170, 175, 255), grid = IM_COL32(60, 60, 68, 255),
              text = IM_COL32(200, 200, 200, 255);
  dl->AddRectFilled(o, ImVec2(o.x + size.x, o.y + size.y), IM_COL32(25, 25, 30, 255));
  const ImVec2 p0(o.x + left, o.y + size.y - bottom), p1(o.x + size.x - right, o.y + top);  // plot corners
  auto P = [&](float tt, float v) {
    return ImVec2(p0.x + (p1.x - p0.x) * tt / tmax, p0.y - (p0.y - p1.y) * std::log10(1.0f + v) / logMax);
  };
  // y: a grid line per decade, labelled as often as the labels fit.
  const float decadePx = (p0.y - p1.y) / logMax;
  const int labelEvery = std::max(1, static_cast<int>(std::ceil(lh / std::max(decadePx, 1.0f))));
  int decade = 0;
  for (double v = 1; v <= maxV * 1.0001; v *= 10, ++decade) {
    const float y = P(0, static_cast<float>(v)).y;
    dl->AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), grid);
    if (decade % labelEvery) continue;
    const std::string l = countLabel(v);
    dl->AddText(ImVec2(p0.x - 4 - ImGui::CalcTextSize(l.c_str()).x, y - lh / 2), text, l.c_str());
  }
  // x: seconds at a round step.
  const double step = niceStep(tmax, std::max(2, static_cast<int>((p1.x - p0.x) / 60)));
  for (double s = 0; s <= tmax + 1e-9; s += step) {
    const float x = P(static_cast<float>(s), 0).x;
    dl->AddLine(ImVec2(x, p0.y), ImVec2(x, p0.y + 3), axis);
    char buf[16];
    std::snprintf(buf, sizeof buf, "%g", s);
    dl->AddText(ImVec2(x - ImGui::CalcTextSize(buf).x / 2, p0.y + 3), text, buf);
  }
  dl->AddLine(ImVec2(p0.x, p0.y), ImVec2(p1.x, p0.y), axis);
  dl->AddLine(ImVec2(p0.x, p0.y), ImVec2(p0.x, p1.y), axis);
  dl->AddText(ImVec2(p1.x - ImGui::CalcTextSize("s").x, p0.y + 3 - lh), text, "s");
  std::vector<ImVec2> pts;
  for (size_t c = 0; c < series.size(); ++c) {
    pts.clear();
    for (size_t i = 0; i < series[c].size(); ++i) pts.push_back(P(times[i], series[c][i]));
    const Rgb rgb = c < prog.size() ? prog[c].rgb : Rgb{200, 200, 200};
    if (pts.size() >= 2)
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(rgb[0], rgb[1], rgb[2], 255), 0, 1.5f);
  }
  const float x = P(static_cast<float>(wb.runState().time), 0).x;
  dl->AddLine(ImVec2(x, p1.y), ImVec2(x, p0.y), IM_COL32(255, 255, 255, 160));
  dl->AddText(ImVec2(o.x + 4, o.y + 2), text, title);
  for (const Item& it : legend) {
    const ColorProgressView& p = prog[it.c];
    const ImVec2 a(o.x + it.at.x, o.y + it.at.y);
    dl->AddRectFilled(ImVec2(a.x, a.y + 2), ImVec2(a.x + lh - 4, a.y + lh - 2),
                      IM_COL32(p.rgb[0], p.rgb[1], p.rgb[2], 255));
    dl->AddText(ImVec2(a.x + lh, a.y), p.active ? IM_COL32(255, 255, 255, 255) : text, p.name.c_str());
  }
  if (hovered) {
    const float mt = std::clamp((ImGui::GetIO().MousePos.x - p0.x) / (p1.x - p0.x), 0.0f, 1.0f) * tmax;
    const size_t i =
        std::min<size_t>(std::lower_bound(times.begin(), times.end(), mt) - times.begin(), times.size() - 1);
    ImGui::BeginTooltip();
    ImGui::Text("t = %.1f s: pixels in each color's Gaussian", times[i]);
    for (size_t c = 0; c < series.size() && c < prog.size(); ++c)
      if (i < series[c].size()) ImGui::Text("  %s  %.0f", prog[c].name.c_str(), series[c][i]);
    ImGui::EndTooltip();
  }
}

}  // namespace

void drawColorsTablePanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::ColorsTable), &wb.visible(Panel::ColorsTable))) {
    ImGui::End();
    return;
  }
  // The shown map's colors when a color map is shown, else the world's (Workbench::colorRows).
  const std::vector<ColorRow> rows = wb.colorRows();
  const bool mapShown = wb.mapShown();
  ImGui::Text("corrections: %zu", wb.correctionCount());
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("map corrections painted in the Camera panel's pixel inspector (and those of a loaded map)");
  if (mapShown) {
    ImGui::SameLine();
    ImGui::TextDisabled("colors of the opened color map");
  }
  // The plot is the run's history: not the map's.
  const float plotH = wb.timeline() && !mapShown ? std::max(110.0f, ImGui::GetContentRegionAvail().y * 0.45f) : 0.0f;
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("colors", 5, flags, ImVec2(0, ImGui::GetContentRegionAvail().y - plotH))) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("Color");
    ImGui::TableSetupColumn("Mean Y/Cb/Cr");
    ImGui::TableSetupColumn("Var Y/Cb/Cr");
    ImGui::TableSetupColumn("N");
    ImGui::TableSetupColumn("State");
    ImGui::TableHeadersRow();
    for (size_t ri = 0; ri < rows.size(); ++ri) {
      const ColorRow& c = rows[ri];
      const GaussianDisplay* g = c.gaussian ? &*c.gaussian : nullptr;
      const ColorProgressView* p = c.progress ? &*c.progress : nullptr;
      ImGui::TableNextRow();
      if (p && p->active) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, IM_COL32(70, 70, 30, 255));
      ImGui::TableNextColumn();
      ImGui::ColorButton(("##" + c.name).c_str(), ImVec4(c.rgb[0] / 255.f, c.rgb[1] / 255.f, c.rgb[2] / 255.f, 1),
                         ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
      ImGui::SameLine();
      // Clicking a row selects the color in every panel (again: deselects); a map's color
      // the world does not have cannot be selected.
      const bool sel = c.worldColor >= 0 && wb.document().selectedColor() == c.worldColor;
      ImGui::PushID(static_cast<int>(ri));
      if (ImGui::Selectable(c.name.c_str(), sel, ImGuiSelectableFlags_SpanAllColumns) && c.worldColor >= 0)
        wb.document().selectColor(sel ? -1 : c.worldColor);
      ImGui::PopID();
      ImGui::TableNextColumn();
      // Narrow columns cut these off: the whole value is in a tooltip then.
      char cell[96];
      if (g && g->samples > 0) {
        std::snprintf(cell, sizeof cell, "%.0f %.0f %.0f", g->mean[0], g->mean[1], g->mean[2]);
        textFit(cell);
      } else {
        ImGui::TextDisabled("-");
      }
      ImGui::TableNextColumn();
      if (g && g->samples > 0) {
        std::snprintf(cell, sizeof cell, "%.1f %.1f %.1f", g->var[0], g->var[1], g->var[2]);
        textFit(cell);
      } else {
        ImGui::TextDisabled("-");
      }
      ImGui::TableNextColumn();
      if (g) ImGui::Text("%d", g->samples);
      ImGui::TableNextColumn();
      if (c.background)
        ImGui::TextDisabled("background");
      else if (!g)  // before any run every color is without a Gaussian: only some are not scheduled
        ImGui::TextDisabled(c.scheduled ? "no run yet" : "not scheduled");
      else if (p && p->active)
        ImGui::TextColored(ImVec4(1, 0.9f, 0.4f, 1), "learning");
      else if (p && p->gaveUp)
        ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "gave up");
      else if (g->samples <= 0)
        ImGui::TextDisabled("unknown");
      else if (!g->valid || (p && p->learnt && !p->valid))
        ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "invalid");
      else if (p && p->learnt)
        ImGui::TextColored(ImVec4(0.4f, 1, 0.4f, 1), "valid %.1fs", p->timeToLearn);
      else if (!p)
        ImGui::TextColored(ImVec4(0.4f, 1, 0.4f, 1), "in map");
      else
        ImGui::TextColored(ImVec4(0.7f, 0.9f, 0.7f, 1), "partial");
    }
    ImGui::EndTable();
  }
  drawProgressPlot(wb, plotH);
  ImGui::End();
}

}  // namespace cp::views
