// Run control: play/pause/step and a timeline slider over the current RunTimeline.
#include <imgui.h>

#include "panels/panels.hpp"
#include "workbench.hpp"

namespace cp::views {

void drawRunControlPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::RunControl), &wb.visible(Panel::RunControl))) {
    ImGui::End();
    return;
  }
  const RunTimeline* t = wb.timeline();
  if (!t) {
    ImGui::TextDisabled("no run loaded");
    ImGui::End();
    return;
  }
  if (ImGui::Button("|<")) wb.setFrame(0);
  ImGui::SameLine();
  if (ImGui::Button("<")) wb.setFrame(wb.frame() - 1);
  ImGui::SameLine();
  if (ImGui::Button(wb.playing() ? "Pause" : "Play", ImVec2(60, 0))) wb.setPlaying(!wb.playing());
  ImGui::SameLine();
  if (ImGui::Button(">")) wb.setFrame(wb.frame() + 1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) wb.setFrame(t->frameCount() - 1);
  ImGui::SameLine();
  int f = wb.frame();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##timeline", &f, 0, t->frameCount() - 1, "frame %d")) wb.setFrame(f);
  const RunState& s = wb.runState();
  ImGui::Text("t = %.2f s   color: %s   %s", s.time, s.currentColor.empty() ? "-" : s.currentColor.c_str(),
              s.phase.c_str());
  if (s.field.robot)
    ImGui::Text("robot  x %.2f  y %.2f  theta %.0f deg", s.field.robot->x, s.field.robot->y,
                s.field.robot->theta * 180 / 3.14159265358979);
  if (t->scaffold())
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "SCAFFOLD: %s", t->describe().c_str());
  else
    ImGui::TextDisabled("%s", t->describe().c_str());
  if (!wb.statusMessage.empty()) ImGui::TextDisabled("%s", wb.statusMessage.c_str());
  ImGui::End();
}

}  // namespace cp::views
