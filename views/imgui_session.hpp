// ImGui context + OpenGL2 renderer on a RenderContext, shared by both executables.
#pragma once

#include <optional>
#include <string>

#include "chromaplan/views/backend/render_context.hpp"

namespace cp::views {

class ImGuiSession {
 public:
  // iniPath empty: no layout persistence (snapshots). uiScale: the scale when none was
  // chosen (the monitor's HiDPI factor); a scale saved in the ini file wins over it.
  ImGuiSession(RenderContext& ctx, const std::string& iniPath, float uiScale);
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
  void beginFrame();  // platform + renderer NewFrame, ImGui::NewFrame
  void endFrame();    // clears the default framebuffer, renders ImGui into it

  // Font size and widget sizes: 1 = the UI font (asset_paths.hpp) at kFontPixels, or ImGui's
  // 13 px bitmap font when it is missing. A chosen scale is applied before
  // the next frame and saved in the ini file ("[Chromaplan][Settings]", UiScale=).
  float uiScale() const { return scale_; }
  // The TTF file the UI font was read from, "" for ImGui's bitmap font.
  const std::string& fontFile() const { return fontFile_; }
  void setUiScale(float s);
  static constexpr float kMinUiScale = 0.5f, kMaxUiScale = 4.0f;
  static constexpr float kFontPixels = 14.0f;

 private:
  void applyScale(float s);  // fonts and style; outside a frame

  RenderContext& ctx_;
  std::string ini_;
  std::string fontFile_;
  float scale_ = 1.0f;
  bool chosen_ = false;            // a scale from --ui-scale, the View menu or the ini file
  std::optional<float> iniScale_;  // read by the settings handler
  std::optional<float> pending_;   // setUiScale, applied in beginFrame
};

// $XDG_CONFIG_HOME/chromaplan/imgui.ini (or ~/.config/chromaplan/imgui.ini); creates the directory.
std::string defaultImGuiIniPath();

}  // namespace cp::views
