// Export panel: the run's final color models (or those at the current frame, or the
// loaded map) in every run-output format of the color-format registry
// (writeColorMapExports), a stats JSON, the camera frame at native size and PNG
// snapshots of the 3D views. The map corrections painted in the Camera panel go with
// them (Workbench::exportBundle). The directory defaults to one next to the world or log.
// Every file is written atomically; existing files need confirmation.
#include <imgui.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "chromaplan/color/color_formats.hpp"

#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/panels/text_fit.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

namespace {
// A button that moves to the next line when it would not fit on this one.
bool flowButton(const char* label, bool first) {
  if (!first) sameLineIfFits(buttonWidth(label));
  return ImGui::Button(label);
}
}  // namespace

void drawExportPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::Export), &wb.visible(Panel::Export))) {
    ImGui::End();
    return;
  }
  const bool have = wb.currentModels() != nullptr;
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("directory", wb.exportDirBuffer(), wb.exportDirBufferSize());
  if (ImGui::IsItemHovered() && !ImGui::IsItemActive()) ImGui::SetTooltip("%s", wb.exportDirBuffer());
  const std::string dir = wb.exportDirBuffer();
  auto in = [&](const std::string& f) { return (std::filesystem::path(dir) / f).string(); };
  ImGui::BeginDisabled(!have || dir.empty());
  if (flowButton("Color maps", true)) wb.requestExport(Workbench::Export::ColorMaps);
  if (ImGui::IsItemHovered()) {
    static const std::string files = [] {
      std::string list;
      for (const color::ColorFormat& f : color::colorFormats())
        if (!f.runFile.empty() && f.encode) list += (list.empty() ? "" : "\n") + f.runFile + " (" + f.name + ")";
      return list;
    }();
    ImGui::SetTooltip("%s", files.c_str());
  }
  if (flowButton("Stats JSON", false)) wb.requestExport(Workbench::Export::StatsJson);
  ImGui::EndDisabled();
  ImGui::BeginDisabled(dir.empty());
  if (flowButton("Camera PNG", false)) wb.requestExport(Workbench::Export::Camera);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "camera_raw.png: the frame at its own size; camera_labels.png: its segmentation by the shown map");
  static const struct {
    const char* label;
    Panel panel;
    const char* file;
  } kShots[] = {{"Field PNG", Panel::Field, "field.png"}, {"Color space PNG", Panel::ColorSpace, "colorspace.png"}};
  for (const auto& s : kShots) {
    if (flowButton(s.label, false)) {
      const std::string path = in(s.file);
      wb.writeOrAsk({path}, [&wb, path, p = s.panel] {
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
        wb.requestScreenshot(path, p);
      });
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the panel as shown, from the next frame");
  }
  ImGui::EndDisabled();
  if (!have) {
    ImGui::TextDisabled("nothing to export yet: run learning or open a log / color map");
  } else if (wb.timeline()) {
    bool current = wb.exportCurrentFrame();
    if (ImGui::Checkbox("current frame", &current)) wb.setExportCurrentFrame(current);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("export the models at the shown frame instead of the run's final ones");
    ImGui::SameLine();
    if (wb.exportCurrentFrame())
      ImGui::TextDisabled("models at frame %d (t %.2f s)", wb.frame(), wb.runState().time);
    else
      ImGui::TextDisabled("the run's final models");
  }
  ImGui::PushTextWrapPos(0);
  if (have && wb.correctionCount() > 0)
    ImGui::TextDisabled("with %zu map corrections (in every table; listed in colormap.cpmap and the JSON)",
                        wb.correctionCount());
  if (!wb.statusMessage.empty()) ImGui::TextUnformatted(wb.statusMessage.c_str());
  ImGui::PopTextWrapPos();
  ImGui::End();
}

}  // namespace cp::views
