// Run control: start a learning run (worker thread, progress bar), play/pause,
// step frame / phase / color, and a timeline slider over the RecordedRun; the
// planner's phase, color, timers, rotation and last event at the current frame.
#include <imgui.h>

#include <cmath>

#include "chromaplan/util/math.hpp"
#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

namespace {

void bar(const char* label, double value, double limit, const char* unit) {
  const float frac = limit > 0 ? static_cast<float>(std::min(1.0, std::max(0.0, value / limit))) : 0.0f;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s %.1f / %.1f %s", label, value, limit, unit);
  ImGui::ProgressBar(frac, ImVec2(200, 0), buf);
}
}  // namespace

void drawRunControlPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::RunControl), &wb.visible(Panel::RunControl))) {
    ImGui::End();
    return;
  }
  RunPlayer& player = wb.player();
  const RunJob& job = player.job();
  if (job.running()) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "learning: %s", job.status().c_str());
    ImGui::ProgressBar(job.progress(), ImVec2(-90, 0), buf);
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(-1, 0))) player.job().cancel();
  } else {
    if (ImGui::Button("Run learning...")) wb.openRunDialog();
    ImGui::SameLine();
    ImGui::TextDisabled("seed %llu%s%s", static_cast<unsigned long long>(player.request().seed),
                        player.request().recovery ? ", recovery" : "",
                        player.request().illumination.empty() ? "" : (", " + player.request().illumination).c_str());
  }
  const RunTimeline* t = player.timeline();
  if (!t) {
    ImGui::TextDisabled(wb.cameraStream() ? "live camera stream (no run)" : "no run loaded");
    if (!wb.statusMessage.empty()) ImGui::TextDisabled("%s", wb.statusMessage.c_str());
    ImGui::End();
    return;
  }
  if (ImGui::Button("|<")) player.setFrame(0);
  ImGui::SameLine();
  if (ImGui::Button("<")) player.setFrame(player.frame() - 1);
  ImGui::SameLine();
  if (ImGui::Button(player.playing() ? "Pause" : "Play", ImVec2(60, 0))) player.setPlaying(!player.playing());
  ImGui::SameLine();
  if (ImGui::Button(">")) player.setFrame(player.frame() + 1);
  ImGui::SameLine();
  if (ImGui::Button("phase>")) player.stepPhase();
  ImGui::SameLine();
  if (ImGui::Button("color>")) player.stepColor();
  ImGui::SameLine();
  if (ImGui::Button(">|")) player.setFrame(t->frameCount() - 1);
  ImGui::SameLine();
  int f = player.frame();
  ImGui::SetNextItemWidth(-1);
  char fmt[64];
  std::snprintf(fmt, sizeof fmt, "frame %%d  (%.2f s)", t->timeOf(f));
  if (ImGui::SliderInt("##timeline", &f, 0, t->frameCount() - 1, fmt)) player.setFrame(f);
  const RunState& s = player.state();
  ImGui::Text("t = %.2f s   %s   color %s (%d/%d done)   target %s", s.time, s.phase.c_str(),
              s.currentColor.empty() ? "-" : s.currentColor.c_str(), s.colorsDone, s.colorsTotal,
              s.target.empty() ? "-" : s.target.c_str());
  bar("time", s.timeInColor, s.timeLimit, "s");
  ImGui::SameLine();
  bar("rotation", s.rotation * 180 / kPi, s.rotationLimit * 180 / kPi, "deg");
  if (s.recoveries > 0) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "recoveries %d", s.recoveries);
  }
  if (s.field.robot)
    ImGui::Text("estimate x %.2f y %.2f th %.0f deg", s.field.robot->x, s.field.robot->y,
                s.field.robot->theta * 180 / kPi);
  if (s.field.robotTruth) {
    ImGui::SameLine();
    const double ex =
        s.field.robot ? std::hypot(s.field.robot->x - s.field.robotTruth->x, s.field.robot->y - s.field.robotTruth->y)
                      : 0;
    ImGui::TextDisabled("  truth x %.2f y %.2f (error %.2f m)", s.field.robotTruth->x, s.field.robotTruth->y, ex);
  }
  ImGui::TextWrapped("event: %s", s.event.empty() ? "-" : s.event.c_str());
  if (wb.runStale()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.6f, 0.2f, 1));
    ImGui::TextWrapped("stale: the world was edited after this run (Ctrl+R runs it again)");
    ImGui::PopStyleColor();
  }
  ImGui::TextDisabled("%s", t->describe().c_str());
  ImGui::End();
}

}  // namespace cp::views
