#include "chromaplan/views/imgui_session.hpp"

#include <GL/gl.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "chromaplan/views/asset_paths.hpp"
#include "chromaplan/views/frame_damage.hpp"
#include "chromaplan/views/redraw.hpp"

namespace cp::views {

namespace {
float clampScale(float s) {
  return std::clamp(s, ImGuiSession::kMinUiScale, ImGuiSession::kMaxUiScale);
}
}  // namespace

ImGuiSession::ImGuiSession(RenderContext& ctx, const std::string& iniPath, float uiScale) : ctx_(ctx), ini_(iniPath) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = ini_.empty() ? nullptr : ini_.c_str();
  // No ImGuiConfigFlags_NavEnableKeyboard: with keyboard navigation on, Space and the
  // arrows both drive the workbench's global shortcuts and activate whatever menu item
  // or widget navigation last highlighted. Mouse and shortcuts are the workbench's input.
  ImGuiSettingsHandler h;
  h.TypeName = "Chromaplan";
  h.TypeHash = ImHashStr("Chromaplan");
  h.UserData = this;
  h.ReadOpenFn = [](ImGuiContext*, ImGuiSettingsHandler*, const char* name) -> void* {
    return std::strcmp(name, "Settings") == 0 ? reinterpret_cast<void*>(1) : nullptr;
  };
  h.ReadLineFn = [](ImGuiContext*, ImGuiSettingsHandler* self, void*, const char* line) {
    auto* me = static_cast<ImGuiSession*>(self->UserData);
    float s = 0;
    if (std::sscanf(line, "UiScale=%f", &s) == 1 && std::isfinite(s))
      me->iniScale_ = clampScale(s);
    else if (line[0])
      me->appSettings_.emplace_back(line);  // the application's (recent files, tiling)
  };
  h.WriteAllFn = [](ImGuiContext*, ImGuiSettingsHandler* self, ImGuiTextBuffer* buf) {
    const auto* me = static_cast<const ImGuiSession*>(self->UserData);
    if (!me->chosen_ && me->appSettings_.empty()) return;
    buf->appendf("[%s][Settings]\n", self->TypeName);
    if (me->chosen_) buf->appendf("UiScale=%.3f\n", me->scale_);  // the monitor's scale is not a setting
    for (const std::string& l : me->appSettings_) buf->appendf("%s\n", l.c_str());
    buf->append("\n");
  };
  ImGui::GetCurrentContext()->SettingsHandlers.push_back(h);
  // Read now rather than in the first NewFrame, so the saved scale builds the first font atlas.
  if (!ini_.empty()) ImGui::LoadIniSettingsFromDisk(ini_.c_str());
  ImGui::StyleColorsDark();
  scale_ = clampScale(uiScale);
  if (iniScale_) {
    scale_ = *iniScale_;
    chosen_ = true;
  }
  applyScale(scale_);
  ctx_.initImGuiPlatform();
  ImGui_ImplOpenGL2_Init();
}

void ImGuiSession::applyScale(float s) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  // Rasterize the font at the scaled size (crisp, unlike FontGlobalScale's stretching).
  const std::string ttf = uiFontPath();
  ImFont* font = nullptr;
  if (!ttf.empty()) font = io.Fonts->AddFontFromFileTTF(ttf.c_str(), std::round(kFontPixels * s));
  if (!font) {
    static bool told = false;  // once, not at every scale change
    if (!told)
      std::fprintf(stderr, "chromaplan: UI font %s; using ImGui's bitmap font (apt-get install fonts-dejavu-core)\n",
                   ttf.empty() ? "DejaVuSans.ttf was not found at build time or is gone" : "could not be read");
    told = true;
    ImFontConfig cfg;
    cfg.SizePixels = std::round(13.0f * s);
    io.Fonts->AddFontDefault(&cfg);
  }
  fontFile_ = font ? ttf : std::string();
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  style.ScaleAllSizes(s);
  ImGui::GetStyle() = style;
}

void ImGuiSession::setAppSettings(std::vector<std::string> lines) {
  if (lines == appSettings_) return;
  appSettings_ = std::move(lines);
  ImGui::MarkIniSettingsDirty();
}

void ImGuiSession::setUiScale(float s) {
  pending_ = clampScale(s);
}

ImGuiSession::~ImGuiSession() {
  releaseFramebuffer();
  ImGui_ImplOpenGL2_Shutdown();
  ctx_.shutdownImGuiPlatform();
  ImGui::DestroyContext();
}

void ImGuiSession::beginFrame() {
  if (pending_) {
    scale_ = *pending_;
    pending_.reset();
    chosen_ = true;
    applyScale(scale_);
    ImGui_ImplOpenGL2_DestroyFontsTexture();  // NewFrame uploads the new atlas
    last_.reset();                            // which may come back under the old name: redraw all
    ImGui::MarkIniSettingsDirty();
  }
  ImGui_ImplOpenGL2_NewFrame();
  ctx_.newImGuiFrame();
  ImGui::NewFrame();
}

namespace {
template <class T>
void append(std::vector<char>& out, const T& v) {
  const char* p = reinterpret_cast<const char*>(&v);
  out.insert(out.end(), p, p + sizeof v);
}
// Everything that decides the frame's pixels, field by field (ImDrawCmd has padding).
void drawDataBytes(const ImDrawData& dd, uint64_t textures, std::vector<char>& out) {
  out.clear();
  append(out, dd.DisplayPos);
  append(out, dd.DisplaySize);
  append(out, dd.FramebufferScale);
  append(out, textures);
  for (int i = 0; i < dd.CmdListsCount; ++i) {
    const ImDrawList& l = *dd.CmdLists[i];
    const char* v = reinterpret_cast<const char*>(l.VtxBuffer.Data);
    out.insert(out.end(), v, v + l.VtxBuffer.size_in_bytes());
    const char* x = reinterpret_cast<const char*>(l.IdxBuffer.Data);
    out.insert(out.end(), x, x + l.IdxBuffer.size_in_bytes());
    for (const ImDrawCmd& c : l.CmdBuffer) {
      append(out, c.ClipRect);
      append(out, c.TextureId);
      append(out, c.VtxOffset);
      append(out, c.IdxOffset);
      append(out, c.ElemCount);
      append(out, c.UserCallback);
      append(out, c.UserCallbackData);
    }
  }
}
}  // namespace

bool ImGuiSession::endFrame(bool force) {
  ImGui::Render();
  drawDataBytes(*ImGui::GetDrawData(), textureChanges(), next_);
  const std::vector<unsigned> changedTextures = takeChangedTextures();
  force = ctx_.takeDamage() || force;  // taken either way: it is about this frame
  if (!force && !drawEveryFrame() && next_ == drawn_) return false;
  drawn_.swap(next_);
  presentRects_.reset();
  if (partial_ && !drawEveryFrame() && drawPartial(changedTextures, force)) return true;
  last_.reset();  // the own framebuffer, if any, is behind now
  redrawShare_ = 1.0;
  glViewport(0, 0, ctx_.framebufferWidth(), ctx_.framebufferHeight());
  glDisable(GL_SCISSOR_TEST);
  glClearColor(kClearColor[0], kClearColor[1], kClearColor[2], kClearColor[3]);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
  return true;
}

void ImGuiSession::present() {
  if (presentRects_)
    ctx_.presentRegions(*presentRects_);
  else
    ctx_.swapBuffers();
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
