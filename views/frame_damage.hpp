// Drawing on demand, within a frame: which parts of the window a new ImGui frame changes.
// A frame that is drawn only because a run moves on (the Field 3D image, the time slider,
// a table cell) looks like the last one almost everywhere; ImGuiSession redraws only the
// rectangles found here into its own framebuffer, which keeps the rest of the last frame
// (llvmpipe fills every pixel in software, so pixels not drawn are time saved).
// No GL: the frames are compared as ImGui draw data, so this is unit-tested on its own.
#pragma once

#include <imgui.h>

#include <optional>
#include <string>
#include <vector>

#include "chromaplan/views/backend/render_context.hpp"  // PixelRect

namespace cp::views {

// One frame's draw data, copied (ImGui reuses its buffers).
struct FrameRecord {
  struct Cmd {
    ImVec4 clip;
    ImTextureID texture;
    unsigned vtxOffset, idxOffset, elemCount;
    ImDrawCallback callback;
    void* callbackData;
  };
  struct List {
    std::string owner;
    std::vector<ImDrawVert> vtx;
    std::vector<ImDrawIdx> idx;
    std::vector<Cmd> cmds;
  };
  ImVec2 displayPos{0, 0}, displaySize{0, 0}, fbScale{1, 1};
  std::vector<List> lists;

  static FrameRecord of(const ImDrawData& d);
  int fbWidth() const { return static_cast<int>(displaySize.x * fbScale.x); }
  int fbHeight() const { return static_cast<int>(displaySize.y * fbScale.y); }
};

// The rectangles where `next` can differ from `last` on screen: every triangle that moved,
// changed color or texture coordinates, or samples a texture in `changedTextures` (new
// pixels under the same name), in both frames; a window whose commands changed in any
// other way, as a whole. The whole window when the frames cannot be matched (size, scale,
// windows opened, closed or reordered). Overlapping rectangles are merged; many small ones
// become their bounding box.
std::vector<PixelRect> frameDamage(const FrameRecord& last, const FrameRecord& next,
                                   const std::vector<ImTextureID>& changedTextures);

// The command that paints the most of `r` with an opaque, axis-aligned image over part of
// `r` of all that paint (a single quad right after the callback `opaqueStart`, which turns blending off: the
// VTK views and the camera image), and the pixels of `r` it covers whole. Nothing drawn
// before it can show there, so a redraw of those pixels may start at it.
struct OpaqueCover {
  size_t list = 0, cmd = 0;
  PixelRect covered;
};
std::optional<OpaqueCover> opaqueCover(const FrameRecord& f, const PixelRect& r, ImDrawCallback opaqueStart);
// `r` without `hole` (inside it): up to four rectangles.
std::vector<PixelRect> around(const PixelRect& r, const PixelRect& hole);

}  // namespace cp::views
