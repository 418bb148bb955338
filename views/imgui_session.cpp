#include "chromaplan/views/imgui_session.hpp"

#include <GL/gl.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <cstdlib>
#include <filesystem>

namespace cp::views {

ImGuiSession::ImGuiSession(RenderContext& ctx, const std::string& iniPath, float fontScale) : ctx_(ctx), ini_(iniPath) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = ini_.empty() ? nullptr : ini_.c_str();
  if (!ctx.headless()) io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;  // no key map off-screen
  ImGui::StyleColorsDark();
  if (fontScale > 1.01f) {
    // HiDPI: rasterize the default font at the scaled size (crisper than FontGlobalScale).
    ImFontConfig cfg;
    cfg.SizePixels = 13.0f * fontScale;
    io.Fonts->AddFontDefault(&cfg);
    ImGui::GetStyle().ScaleAllSizes(fontScale);
  }
  ctx_.initImGuiPlatform();
  ImGui_ImplOpenGL2_Init();
}

ImGuiSession::~ImGuiSession() {
  ImGui_ImplOpenGL2_Shutdown();
  ctx_.shutdownImGuiPlatform();
  ImGui::DestroyContext();
}

void ImGuiSession::beginFrame() {
  ImGui_ImplOpenGL2_NewFrame();
  ctx_.newImGuiFrame();
  ImGui::NewFrame();
}

void ImGuiSession::endFrame() {
  ImGui::Render();
  glViewport(0, 0, ctx_.framebufferWidth(), ctx_.framebufferHeight());
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
}

std::string defaultImGuiIniPath() {
  namespace fs = std::filesystem;
  fs::path base;
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x)
    base = x;
  else if (const char* h = std::getenv("HOME"); h && *h)
    base = fs::path(h) / ".config";
  else
    return "imgui.ini";
  const fs::path dir = base / "chromaplan";
  std::error_code ec;
  fs::create_directories(dir, ec);
  return (dir / "imgui.ini").string();
}

}  // namespace cp::views
