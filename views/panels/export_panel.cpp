// Export panel: the color models at the current frame (or the loaded map for a
// camera stream) in every run-output format of the color-format registry
// (writeColorMapExports), a stats JSON, and PNG snapshots of a view. The map
// corrections painted in the Camera panel go with them (Workbench::exportBundle). Every file
// is written atomically; existing files need confirmation.
#include <imgui.h>

#include <filesystem>
#include <string>

#include "chromaplan/color/color_formats.hpp"

#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

void drawExportPanel(Workbench& wb) {
  if (!ImGui::Begin(panelTitle(Panel::Export), &wb.visible(Panel::Export))) {
    ImGui::End();
    return;
  }
  const bool have = wb.currentModels() != nullptr;
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("directory", wb.exportDirBuffer(), wb.exportDirBufferSize());
  const std::string dir = wb.exportDirBuffer();
  ImGui::BeginDisabled(!have || dir.empty());
  if (ImGui::Button("Color maps")) {
    const auto existing = wb.existingExportFiles(dir);
    if (existing.empty())
      wb.exportColorMaps(dir, nullptr);
    else
      wb.promptOverwrite(std::to_string(existing.size()) + " export file(s) already exist in " + dir + " (e.g. " +
                             existing.front() + ").\nOverwrite them?",
                         [&wb, dir] { wb.exportColorMaps(dir, nullptr); });
  }
  if (ImGui::IsItemHovered()) {
    static const std::string files = [] {
      std::string list;
      for (const color::ColorFormat& f : color::colorFormats())
        if (!f.runFile.empty() && f.encode) list += (list.empty() ? "" : "\n") + f.runFile + " (" + f.name + ")";
      return list;
    }();
    ImGui::SetTooltip("%s", files.c_str());
  }
  ImGui::SameLine();
  if (ImGui::Button("Stats JSON")) {
    const std::string path = (std::filesystem::path(dir) / "color_stats.json").string();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
      wb.exportStatsJson(path, nullptr);
    else
      wb.promptOverwrite(path + " exists. Overwrite?", [&wb, path] { wb.exportStatsJson(path, nullptr); });
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  static const struct {
    const char* label;
    Panel panel;
    const char* file;
  } kShots[] = {{"Field PNG", Panel::Field, "field.png"},
                {"Camera PNG", Panel::Camera, "camera.png"},
                {"Color space PNG", Panel::ColorSpace, "colorspace.png"}};
  ImGui::BeginDisabled(dir.empty());
  for (const auto& s : kShots) {
    if (ImGui::Button(s.label)) {
      const std::string path = (std::filesystem::path(dir) / s.file).string();
      auto shoot = [&wb, path, p = s.panel] {
        std::error_code ec;
        std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
        wb.requestScreenshot(path, p);
      };
      std::error_code ec;
      if (std::filesystem::exists(path, ec))
        wb.promptOverwrite(path + " exists. Overwrite?", shoot);
      else
        shoot();
    }
    ImGui::SameLine();
  }
  ImGui::NewLine();
  ImGui::EndDisabled();
  if (!have)
    ImGui::TextDisabled("nothing to export yet: run learning or open a log / color map");
  else if (wb.timeline())
    ImGui::TextDisabled("exports the models at frame %d (t %.2f s)", wb.frame(), wb.runState().time);
  if (have && wb.correctionCount() > 0)
    ImGui::TextDisabled("with %zu map corrections (in every table; listed in colormap.cpmap and the JSON)",
                        wb.correctionCount());
  if (!wb.statusMessage.empty()) ImGui::TextWrapped("%s", wb.statusMessage.c_str());
  ImGui::End();
}

}  // namespace cp::views
