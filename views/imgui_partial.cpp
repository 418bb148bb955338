// ImGuiSession's partial redraw (frame_damage.hpp): only the damaged rectangles are
// cleared and drawn again (every draw command clipped to the rectangle) into a framebuffer
// that keeps the last frame. Where the context can show parts of its back buffer without a
// swap (RenderContext::presentRegions) that is the window's back buffer, and only those
// rectangles are shown; else a framebuffer of the session's own, copied whole to the back
// buffer (whose contents after a swap are undefined) and swapped.
// vtk_glew.h: the GLEW that VTK links (vtk_texture_view.cpp uses it the same way).
#include <vtk_glew.h>

#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <algorithm>

#include "chromaplan/views/frame_damage.hpp"
#include "chromaplan/views/imgui_session.hpp"
#include "chromaplan/views/vtk/vtk_texture_view.hpp"

namespace cp::views {

namespace {

// The framebuffer object entry points come from GLEW, which VTK initialises on its first
// render; a frame may come before any VTK view has rendered.
bool haveFramebuffers() {
  if (!glGenFramebuffers) glewInit();
  return glGenFramebuffers && glBindFramebuffer && glBlitFramebuffer && glFramebufferTexture2D &&
         glCheckFramebufferStatus && glDeleteFramebuffers;
}

}  // namespace

void ImGuiSession::releaseFramebuffer() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (fboTex_) glDeleteTextures(1, &fboTex_);
  fbo_ = fboTex_ = 0;
  fboW_ = fboH_ = 0;
  last_.reset();
}

bool ImGuiSession::drawPartial(const std::vector<unsigned>& changedTextures, bool whole) {
  ImDrawData* dd = ImGui::GetDrawData();
  const int w = ctx_.framebufferWidth(), h = ctx_.framebufferHeight();
  // Where the window can be shown in parts without a swap, its back buffer is never swapped
  // and keeps the last frame itself: draw there. Else into the own framebuffer.
  const bool direct = ctx_.canPresentRegions();
  if (w <= 0 || h <= 0 || (!direct && !haveFramebuffers())) return false;
  if (!direct && (!fbo_ || w != fboW_ || h != fboH_)) {
    releaseFramebuffer();
    glGenTextures(1, &fboTex_);
    glBindTexture(GL_TEXTURE_2D, fboTex_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, fboTex_, 0);
    const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!ok) {
      releaseFramebuffer();
      partial_ = false;  // not on this GL: draw whole frames from now on
      return false;
    }
    fboW_ = w;
    fboH_ = h;
  }
  auto next = std::make_unique<FrameRecord>(FrameRecord::of(*dd));
  std::vector<ImTextureID> changed;
  for (unsigned t : changedTextures) changed.push_back(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(t)));
  const bool keep = last_ && next->fbWidth() == w && next->fbHeight() == h;
  const std::vector<PixelRect> rects =
      keep ? frameDamage(*last_, *next, changed) : std::vector<PixelRect>{{0, 0, w, h}};
  long area = 0;
  if (!direct) glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, w, h);
  glClearColor(kClearColor[0], kClearColor[1], kClearColor[2], kClearColor[3]);
  // Clears `r` (unless an opaque image covers it) and draws it from command `cmd` of list `list` on.
  auto pass = [&](const PixelRect& r, size_t list, size_t cmd, bool clear) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(r.x0, h - r.y1, r.x1 - r.x0, r.y1 - r.y0);
    if (clear) glClear(GL_COLOR_BUFFER_BIT);
    // Every command clipped to the rectangle, in ImGui's coordinates; an empty clip
    // rectangle is skipped by the renderer.
    const float x0 = dd->DisplayPos.x + r.x0 / dd->FramebufferScale.x,
                y0 = dd->DisplayPos.y + r.y0 / dd->FramebufferScale.y;
    const float x1 = dd->DisplayPos.x + r.x1 / dd->FramebufferScale.x,
                y1 = dd->DisplayPos.y + r.y1 / dd->FramebufferScale.y;
    for (size_t li = 0; li < static_cast<size_t>(dd->CmdListsCount); ++li) {
      ImDrawList& l = *dd->CmdLists[li];
      for (size_t ci = 0; ci < static_cast<size_t>(l.CmdBuffer.Size); ++ci) {
        const ImVec4& c = next->lists[li].cmds[ci].clip;
        ImVec4 k(std::max(c.x, x0), std::max(c.y, y0), std::min(c.z, x1), std::min(c.w, y1));
        const bool before = li < list || (li == list && ci < cmd);
        if (before || k.z <= k.x || k.w <= k.y) k = ImVec4(x0, y0, x0, y0);
        l.CmdBuffer[static_cast<int>(ci)].ClipRect = k;
      }
    }
    ImGui_ImplOpenGL2_RenderDrawData(dd);
  };
  for (const PixelRect& r : rects) {
    area += r.area();
    // Under an opaque image (a VTK view) nothing drawn before it shows: start there.
    const auto cover = opaqueCover(*next, r, opaqueImageStart());
    if (!cover) {
      pass(r, 0, 0, true);
      continue;
    }
    pass(cover->covered, cover->list, cover->cmd, false);
    for (const PixelRect& rest : around(r, cover->covered)) pass(rest, 0, 0, true);
  }
  // The draw data as ImGui made it (a screenshot of a panel reads nothing from it, but keep it true).
  for (int li = 0; li < dd->CmdListsCount; ++li)
    for (int ci = 0; ci < dd->CmdLists[li]->CmdBuffer.Size; ++ci)
      dd->CmdLists[li]->CmdBuffer[ci].ClipRect =
          next->lists[static_cast<size_t>(li)].cmds[static_cast<size_t>(ci)].clip;
  glDisable(GL_SCISSOR_TEST);
  if (direct) {
    // `keep` is false after anything else drew into the back buffer (a frame drawn whole
    // and swapped) or it was resized: then all of it was drawn again.
    presentRects_ = whole ? std::vector<PixelRect>{{0, 0, w, h}} : rects;
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  redrawShare_ = static_cast<double>(area) / (static_cast<double>(w) * h);
  last_ = std::move(next);
  return true;
}

}  // namespace cp::views
