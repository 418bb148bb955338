// Colors table: the world's palette joined with the current Gaussian statistics.
#include <imgui.h>

#include <cmath>

#include "panels/panels.hpp"
#include "workbench.hpp"

namespace cp::views {

void drawColorsTablePanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::ColorsTable), &wb.visible(Panel::ColorsTable))) {
    ImGui::End();
    return;
  }
  const World& w = wb.world();
  const auto& gs = wb.runState().gaussians;
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("colors", 5, flags)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("Color");
    ImGui::TableSetupColumn("Mean Y/Cb/Cr");
    ImGui::TableSetupColumn("Sigma");
    ImGui::TableSetupColumn("N");
    ImGui::TableSetupColumn("State");
    ImGui::TableHeadersRow();
    for (const ColorDef& c : w.colors) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::ColorButton(("##" + c.name).c_str(),
                         ImVec4(c.display[0] / 255.f, c.display[1] / 255.f, c.display[2] / 255.f, 1),
                         ImGuiColorEditFlags_NoTooltip, ImVec2(12, 12));
      ImGui::SameLine();
      ImGui::TextUnformatted(c.name.c_str());
      const GaussianDisplay* g = nullptr;
      for (const auto& x : gs)
        if (x.name == c.name) g = &x;
      ImGui::TableNextColumn();
      if (g && g->samples > 0)
        ImGui::Text("%.0f %.0f %.0f", g->mean[0], g->mean[1], g->mean[2]);
      else
        ImGui::TextDisabled("-");
      ImGui::TableNextColumn();
      if (g && g->samples > 0)
        ImGui::Text("%.1f %.1f %.1f", std::sqrt(g->var[0]), std::sqrt(g->var[1]), std::sqrt(g->var[2]));
      else
        ImGui::TextDisabled("-");
      ImGui::TableNextColumn();
      if (g) ImGui::Text("%d", g->samples);
      ImGui::TableNextColumn();
      if (c.background)
        ImGui::TextDisabled("background");
      else if (!g)
        ImGui::TextDisabled("not scheduled");
      else if (g->samples <= 0)
        ImGui::TextDisabled("unknown");
      else if (!g->valid)
        ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "invalid");
      else
        ImGui::TextColored(ImVec4(0.4f, 1, 0.4f, 1), "learnt");
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace cp::views
