// ImGui context + OpenGL2 renderer on a RenderContext, shared by both executables.
#pragma once

#include <string>

#include "chromaplan/views/backend/render_context.hpp"

namespace cp::views {

class ImGuiSession {
 public:
  // iniPath empty: no layout persistence (snapshots). fontScale: HiDPI factor.
  ImGuiSession(RenderContext& ctx, const std::string& iniPath, float fontScale);
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
  void beginFrame();  // platform + renderer NewFrame, ImGui::NewFrame
  void endFrame();    // clears the default framebuffer, renders ImGui into it

 private:
  RenderContext& ctx_;
  std::string ini_;
};

// $XDG_CONFIG_HOME/chromaplan/imgui.ini (or ~/.config/chromaplan/imgui.ini); creates the directory.
std::string defaultImGuiIniPath();

}  // namespace cp::views
