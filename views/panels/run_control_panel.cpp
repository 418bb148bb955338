// Run control: start a learning run (worker thread, progress bar), play/pause at
// 0.25x..4x, step frame / phase / color, and a timeline slider over the RecordedRun
// with the run's events as ticks under it (hover: what happened; click: go there);
// the planner's phase, color, timers, rotation and last event at the current frame.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "chromaplan/util/math.hpp"
#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/run/timeline_events.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

namespace {

void bar(const char* label, double value, double limit, const char* unit) {
  const float frac = limit > 0 ? static_cast<float>(std::min(1.0, std::max(0.0, value / limit))) : 0.0f;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s %.1f / %.1f %s", label, value, limit, unit);
  ImGui::ProgressBar(frac, ImVec2(200, 0), buf);
}

void speedCombo(RunPlayer& player) {
  static constexpr double kSpeeds[] = {0.25, 0.5, 1, 2, 4};
  char preview[16];
  std::snprintf(preview, sizeof preview, "%gx", player.speed());
  ImGui::SetNextItemWidth(ImGui::CalcTextSize("0.25x").x + ImGui::GetFrameHeight() + 8);
  if (ImGui::BeginCombo("##speed", preview)) {
    for (const double v : kSpeeds) {
      char item[16];
      std::snprintf(item, sizeof item, "%gx", v);
      if (ImGui::Selectable(item, v == player.speed())) player.setSpeed(v);
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("playback speed ([ slower, ] faster)");
}

ImU32 tickColor(const Rgb& c, int a = 255) {
  return IM_COL32(c[0], c[1], c[2], a);
}

// The run's events as ticks under the slider spanning [x0, x0 + w): phase changes short
// and grey, color outcomes full height in the color's display color (a red cap: failed),
// lost / re-localized and relearning in red, green and yellow. Hover names the events
// under the mouse; a click goes to the nearest one.
void drawEventTicks(RunPlayer& player, const RunTimeline& t, float x0, float w) {
  const auto* events = t.events();
  if (!events) return;
  const float h = ImGui::GetTextLineHeight() * 0.8f, grab = ImGui::GetStyle().GrabMinSize;
  const int n = t.frameCount();
  ImGui::SetCursorScreenPos(ImVec2(x0, ImGui::GetCursorScreenPos().y));
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##events", ImVec2(std::max(w, 1.0f), h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(o, ImVec2(o.x + w, o.y + h), IM_COL32(30, 30, 36, 255));
  const ImU32 kFailCap = IM_COL32(255, 60, 60, 255);
  // Phase ticks first, so color and localization ticks stay on top.
  for (int pass = 0; pass < 2; ++pass)
    for (const TimelineEvent& e : *events) {
      const bool phase = e.kind == TimelineEventKind::Phase;
      if (phase != (pass == 0)) continue;
      const float x = std::floor(timelineTickX(e.frame, n, x0, w, grab)) + 0.5f;
      const bool tall = !phase && e.kind != TimelineEventKind::Relocalized && e.kind != TimelineEventKind::RelearnEnd;
      const float top = o.y + (tall ? 0 : h * 0.5f);
      dl->AddLine(ImVec2(x, top), ImVec2(x, o.y + h), tickColor(e.rgb, phase ? 150 : 255), tall ? 2.0f : 1.0f);
      if (e.kind == TimelineEventKind::ColorFailed)
        dl->AddRectFilled(ImVec2(x - 2, o.y), ImVec2(x + 3, o.y + 3), kFailCap);
    }
  const float cx = timelineTickX(player.frame(), n, x0, w, grab);
  dl->AddTriangleFilled(ImVec2(cx - 4, o.y + h), ImVec2(cx + 4, o.y + h), ImVec2(cx, o.y + h - 5),
                        IM_COL32(255, 255, 255, 230));
  if (!ImGui::IsItemHovered()) return;
  const std::vector<int> near = eventsNear(*events, ImGui::GetIO().MousePos.x, 4.0f, n, x0, w, grab);
  if (near.empty()) return;
  if (ImGui::IsItemClicked()) player.setFrame((*events)[near.front()].frame);
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30);
  constexpr size_t kShown = 6;
  for (size_t i = 0; i < near.size() && i < kShown; ++i) {
    const TimelineEvent& e = (*events)[near[i]];
    ImGui::TextColored(ImVec4(e.rgb[0] / 255.f, e.rgb[1] / 255.f, e.rgb[2] / 255.f, 1), "%s", toString(e.kind));
    ImGui::SameLine();
    ImGui::TextWrapped("frame %d (%.2f s): %s", e.frame, e.time, e.label.c_str());
  }
  if (near.size() > kShown)
    ImGui::TextDisabled("... and %zu more here (a wider panel separates them)", near.size() - kShown);
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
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
    ImGui::TextDisabled("seed %llu%s%s%s", static_cast<unsigned long long>(player.request().seed),
                        player.request().recovery ? ", recovery" : "",
                        player.request().unknownStart ? ", unknown start" : "",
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
  speedCombo(player);
  ImGui::SameLine();
  int f = player.frame();
  ImGui::SetNextItemWidth(-1);
  char fmt[64];
  std::snprintf(fmt, sizeof fmt, "frame %%d / %d  (%.2f s)", t->frameCount() - 1, t->timeOf(f));
  if (ImGui::SliderInt("##timeline", &f, 0, t->frameCount() - 1, fmt)) player.setFrame(f);
  const float sliderX = ImGui::GetItemRectMin().x, sliderW = ImGui::GetItemRectSize().x;
  if (wb.showTimelineEvents) drawEventTicks(player, *t, sliderX, sliderW);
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
  ImGui::Checkbox("event ticks", &wb.showTimelineEvents);
  ImGui::SameLine();
  // The description is a long sentence (world, seed, light, frames, colors): wrapped, not cut off.
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", t->describe().c_str());
  ImGui::PopStyleColor();
  ImGui::End();
}

}  // namespace cp::views
