// Colors panel: per schedule color the Gaussian at the current frame (mean,
// sigma, pixel count), validity and turn outcome, and a plot of the pixels
// learnt per color over the run with a marker at the current time. Clicking a
// row selects that color workbench-wide (Workbench::selectColor). Above the table:
// how many map corrections (issue 11) the shown map carries.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/panels/text_fit.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

namespace {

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
  if (size.x < 20 || size.y < 20) return;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##progress", size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(o, ImVec2(o.x + size.x, o.y + size.y), IM_COL32(25, 25, 30, 255));
  auto P = [&](float tt, float v) {
    return ImVec2(o.x + 4 + (size.x - 8) * tt / tmax, o.y + size.y - 4 - (size.y - 8) * std::log10(1.0f + v) / logMax);
  };
  std::vector<ImVec2> pts;
  for (size_t c = 0; c < series.size(); ++c) {
    pts.clear();
    for (size_t i = 0; i < series[c].size(); ++i) pts.push_back(P(times[i], series[c][i]));
    const Rgb rgb = c < prog.size() ? prog[c].rgb : Rgb{200, 200, 200};
    if (pts.size() >= 2)
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(rgb[0], rgb[1], rgb[2], 255), 0, 1.5f);
  }
  const float x = P(static_cast<float>(wb.runState().time), 0).x;
  dl->AddLine(ImVec2(x, o.y), ImVec2(x, o.y + size.y), IM_COL32(255, 255, 255, 160));
  char buf[64];
  std::snprintf(buf, sizeof buf, "pixels learnt, log scale (max %.0f), %.0f s", maxV, tmax);
  dl->AddText(ImVec2(o.x + 6, o.y + 3), IM_COL32(200, 200, 200, 255), buf);
}

}  // namespace

void drawColorsTablePanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::ColorsTable), &wb.visible(Panel::ColorsTable))) {
    ImGui::End();
    return;
  }
  const World& w = wb.world();
  const auto& gs = wb.runState().gaussians;
  const auto& prog = wb.runState().progress;
  ImGui::Text("corrections: %zu", wb.correctionCount());
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("map corrections painted in the Camera panel's pixel inspector (and those of a loaded map)");
  const float plotH = wb.timeline() ? std::max(60.0f, ImGui::GetContentRegionAvail().y * 0.35f) : 0.0f;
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
    for (int ci = 0; ci < static_cast<int>(w.colors.size()); ++ci) {
      const ColorDef& c = w.colors[ci];
      const GaussianDisplay* g = nullptr;
      const ColorProgressView* p = nullptr;
      for (size_t i = 0; i < gs.size(); ++i)
        if (gs[i].name == c.name) g = &gs[i];
      for (const auto& x : prog)
        if (x.name == c.name) p = &x;
      ImGui::TableNextRow();
      if (p && p->active) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, IM_COL32(70, 70, 30, 255));
      ImGui::TableNextColumn();
      ImGui::ColorButton(("##" + c.name).c_str(),
                         ImVec4(c.display[0] / 255.f, c.display[1] / 255.f, c.display[2] / 255.f, 1),
                         ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
      ImGui::SameLine();
      // Clicking a row selects the color in every panel (again: deselects).
      const bool sel = wb.document().selectedColor() == ci;
      if (ImGui::Selectable(c.name.c_str(), sel, ImGuiSelectableFlags_SpanAllColumns))
        wb.document().selectColor(sel ? -1 : ci);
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
      else if (!g)
        ImGui::TextDisabled("not scheduled");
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
