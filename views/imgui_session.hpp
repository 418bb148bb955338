// ImGui context + OpenGL2 renderer on a RenderContext, shared by both executables.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/views/backend/render_context.hpp"

namespace cp::views {

struct FrameRecord;

class ImGuiSession {
 public:
  // iniPath empty: no layout persistence (snapshots). uiScale: the scale when none was
  // chosen (the monitor's HiDPI factor); a scale saved in the ini file wins over it.
  ImGuiSession(RenderContext& ctx, const std::string& iniPath, float uiScale);
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
  void beginFrame();  // platform + renderer NewFrame, ImGui::NewFrame
  // Clears the default framebuffer and renders ImGui into it - unless the frame would look
  // exactly like the last one drawn (same draw data, no texture changed, no window damage:
  // redraw.hpp) and `force` is false. Returns whether it drew; if not, the window still
  // shows the last frame and the caller need not present it.
  bool endFrame(bool force = false);
  // Shows the frame endFrame drew: a partial frame's rectangles only, where the context can
  // (RenderContext::presentRegions), else the whole back buffer (swap).
  void present();
  // Partial redraw (frame_damage.hpp): ImGui redraws only the rectangles that changed, into
  // a framebuffer that keeps the last frame: the window's back buffer where the context can
  // show those rectangles without a swap (canPresentRegions), else one of its own, copied
  // whole to the window. Off (the default, and always with drawEveryFrame()): every drawn
  // frame is drawn whole. The pixels are the same either way.
  void setPartialRedraw(bool on) { partial_ = on; }
  // The share of the window's pixels the last drawn frame redrew (1: all of it).
  double lastRedrawShare() const { return redrawShare_; }

  // Font size and widget sizes: 1 = the UI font (asset_paths.hpp) at kFontPixels, or ImGui's
  // 13 px bitmap font when it is missing. A chosen scale is applied before
  // the next frame and saved in the ini file ("[Chromaplan][Settings]", UiScale=).
  float uiScale() const { return scale_; }
  // The TTF file the UI font was read from, "" for ImGui's bitmap font.
  const std::string& fontFile() const { return fontFile_; }
  void setUiScale(float s);
  // The application's lines of "[Chromaplan][Settings]" (KEY=VALUE, anything but UiScale),
  // as read from the ini file; setAppSettings replaces them for the next save.
  const std::vector<std::string>& appSettings() const { return appSettings_; }
  void setAppSettings(std::vector<std::string> lines);
  static constexpr float kMinUiScale = 0.5f, kMaxUiScale = 4.0f;
  static constexpr float kFontPixels = 14.0f;
  static constexpr float kClearColor[4] = {0.08f, 0.08f, 0.09f, 1.0f};  // the window behind the panels

 private:
  void applyScale(float s);  // fonts and style; outside a frame
  // Renders this frame's draw data into the own framebuffer where it changed and copies it
  // to the window; false if that framebuffer cannot be made (then nothing was drawn).
  // `whole`: copy all of it to the window (it was damaged, or a screenshot reads it).
  bool drawPartial(const std::vector<unsigned>& changedTextures, bool whole);
  void releaseFramebuffer();

  RenderContext& ctx_;
  std::string ini_;
  std::string fontFile_;
  float scale_ = 1.0f;
  bool chosen_ = false;            // a scale from --ui-scale, the View menu or the ini file
  std::optional<float> iniScale_;  // read by the settings handler
  std::optional<float> pending_;   // setUiScale, applied in beginFrame
  std::vector<std::string> appSettings_;
  std::vector<char> drawn_, next_;  // the last drawn frame's draw data, and this one's
  bool partial_ = false;
  double redrawShare_ = 1.0;
  // What present() shows of the back buffer without a swap; none: swap. Set only where
  // partial frames are drawn into the back buffer, which is then never swapped and keeps
  // the last frame; a frame drawn whole (and swapped) is followed by a whole one.
  std::optional<std::vector<PixelRect>> presentRects_;
  std::unique_ptr<FrameRecord> last_;  // what the own framebuffer holds; null: nothing valid
  unsigned fbo_ = 0, fboTex_ = 0;
  int fboW_ = 0, fboH_ = 0;
};

// $XDG_CONFIG_HOME/chromaplan/imgui.ini (or ~/.config/chromaplan/imgui.ini); creates the directory.
std::string defaultImGuiIniPath();

}  // namespace cp::views
