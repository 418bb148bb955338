#include "chromaplan/views/vtk/vtk_texture_view.hpp"

// vtk_glew.h provides GL 2+/3+ entry points through VTK's GLEW, which VTK has
// initialized by the time we call them (after the first Render()).
#include <vtk_glew.h>

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMapper.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextureObject.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "chromaplan/views/redraw.hpp"

namespace cp::views {
namespace {

// The generic window asks its observers whether "its" context is current; it is
// ours and always current while we render.
void isCurrentCallback(vtkObject*, unsigned long, void*, void* callData) {
  *static_cast<bool*>(callData) = true;
}

void disableBlend(const ImDrawList*, const ImDrawCmd*) {
  glDisable(GL_BLEND);
}
// Not ImDrawCallback_ResetRenderState: in ImGui 1.86's OpenGL2 renderer that re-runs
// SetupRenderState, which pushes the projection/modelview matrices again without a
// pop, overflowing the GL matrix stack after a few frames (GL_STACK_OVERFLOW).
void enableBlend(const ImDrawList*, const ImDrawCmd*) {
  glEnable(GL_BLEND);
}

}  // namespace

VtkTextureView::VtkTextureView() {
  win_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  ren_ = vtkSmartPointer<vtkRenderer>::New();
  win_->AddRenderer(ren_);
  win_->SetMultiSamples(0);  // deterministic, and cheap on llvmpipe
  win_->SetOffScreenRendering(1);
  win_->SetFrameBlitModeToNoBlit();
  win_->SetAlphaBitPlanes(0);
  auto cb = vtkSmartPointer<vtkCallbackCommand>::New();
  cb->SetCallback(isCurrentCallback);
  win_->AddObserver(vtkCommand::WindowIsCurrentEvent, cb);
  ren_->SetBackground(0.12, 0.12, 0.14);
  ren_->SetBackgroundAlpha(1.0);
}

VtkTextureView::~VtkTextureView() {
  // Release GL resources while the context is (still) current.
  if (initialized_) win_->Finalize();
}

vtkCamera* VtkTextureView::camera() const {
  return ren_->GetActiveCamera();
}

std::vector<double> VtkTextureView::sceneStamp() const {
  // The camera by value: views reset its clipping range before every render, which marks
  // it modified even when nothing moved.
  vtkCamera* c = camera();
  std::vector<double> s(21);
  c->GetPosition(&s[0]);
  c->GetFocalPoint(&s[3]);
  c->GetViewUp(&s[6]);
  c->GetClippingRange(&s[9]);
  s[11] = c->GetViewAngle();
  s[12] = c->GetParallelScale();
  s[13] = c->GetParallelProjection();
  s[14] = w_;
  s[15] = h_;
  // The background by value too: the renderer's own modification time also moves with
  // worldToImage's SetWorldPoint, which the panels call every frame for their labels.
  ren_->GetBackground(&s[16]);
  // Everything else by modification time (VTK's global counter only grows).
  vtkMTimeType t = ren_->GetViewProps()->GetMTime();
  vtkActorCollection* actors = ren_->GetActors();
  actors->InitTraversal();
  while (vtkActor* a = actors->GetNextActor()) {
    t = std::max(t, a->GetMTime());  // includes its property and transform
    if (vtkMapper* m = a->GetMapper()) {
      t = std::max(t, m->GetMTime());
      if (vtkDataObject* in = m->GetInputDataObject(0, 0)) t = std::max(t, in->GetMTime());
    }
  }
  // Two doubles: an MTime may not fit one exactly.
  s[19] = static_cast<double>(t >> 32);
  s[20] = static_cast<double>(t & 0xffffffffu);
  return s;
}

unsigned int VtkTextureView::render(int w, int h) {
  w = std::max(w, 8);
  h = std::max(h, 8);
  if (!initialized_) {
    win_->SetSize(w, h);
    win_->InitializeFromCurrentContext();
    initialized_ = true;
  }
  if (w != w_ || h != h_) win_->SetSize(w, h);
  w_ = w;
  h_ = h;
  updateScene(w, h);
  if (tex_ && !drawEveryFrame() && sceneStamp() == stamp_) return tex_;
  // ImGui (and other views) changed GL state behind VTK's cache: resync it.
  if (std::getenv("CP_DEBUG_GL"))
    if (GLenum e = glGetError()) std::fprintf(stderr, "gl error 0x%x before VTK render\n", e);
  vtkOpenGLState* state = win_->GetState();
  state->Reset();
  state->Push();
  win_->Render();
  win_->WaitForCompletion();
  state->Pop();
  if (std::getenv("CP_DEBUG_GL"))
    if (GLenum e = glGetError()) std::fprintf(stderr, "gl error 0x%x after VTK render\n", e);
  unsigned int tex = 0;
  if (auto* fbo = win_->GetDisplayFramebuffer())
    if (auto* to = fbo->GetColorAttachmentAsTextureObject(0)) tex = to->GetHandle();
  tex_ = tex;
  ++renders_;
  noteTextureChange(tex);
  stamp_ = sceneStamp();  // after the render: what it modified itself is not a change
  // Leave a neutral state for ImGui's fixed-function OpenGL2 renderer.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glUseProgram(0);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
  return tex;
}

Eigen::Vector2d VtkTextureView::worldToImage(const Eigen::Vector3d& p) const {
  ren_->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
  ren_->WorldToDisplay();
  double d[3];
  ren_->GetDisplayPoint(d);
  return {d[0], h_ - d[1]};
}

void VtkTextureView::orbit(double dx, double dy) {
  vtkCamera* c = camera();
  c->Azimuth(-dx * 0.4);
  c->Elevation(dy * 0.4);
  c->OrthogonalizeViewUp();
  // Keep z up: avoid flipping over the pole.
  double up[3];
  c->GetViewUp(up);
  if (up[2] < 0.05) {
    c->Elevation(-dy * 0.4);
    c->OrthogonalizeViewUp();
  }
  ren_->ResetCameraClippingRange();
}

void VtkTextureView::pan(double dx, double dy) {
  vtkCamera* c = camera();
  double fp[3], pos[3], up[3];
  c->GetFocalPoint(fp);
  c->GetPosition(pos);
  c->GetViewUp(up);
  Eigen::Vector3d f(fp), p(pos), u(up);
  Eigen::Vector3d dir = (f - p).normalized();
  Eigen::Vector3d right = dir.cross(u).normalized();
  u = right.cross(dir).normalized();
  double scale;
  if (c->GetParallelProjection()) {
    scale = 2.0 * c->GetParallelScale() / std::max(h_, 1);
  } else {
    scale = 2.0 * (f - p).norm() * std::tan(c->GetViewAngle() * M_PI / 360.0) / std::max(h_, 1);
  }
  Eigen::Vector3d delta = (-dx * right + dy * u) * scale;
  f += delta;
  p += delta;
  c->SetFocalPoint(f.data());
  c->SetPosition(p.data());
  ren_->ResetCameraClippingRange();
}

void VtkTextureView::zoom(double factor) {
  vtkCamera* c = camera();
  if (c->GetParallelProjection())
    c->SetParallelScale(c->GetParallelScale() / factor);
  else
    c->Dolly(factor);
  ren_->ResetCameraClippingRange();
}

bool VtkTextureView::drawImGui(ImVec2 size, bool interactive) {
  size.x = std::max(size.x, 8.0f);
  size.y = std::max(size.y, 8.0f);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const unsigned int tex = render(static_cast<int>(size.x), static_cast<int>(size.y));
  ImGui::PushID(this);
  ImGui::InvisibleButton(
      "##vtkview", size,
      ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight | ImGuiButtonFlags_MouseButtonMiddle);
  ImGui::PopID();
  const bool hovered = ImGui::IsItemHovered();
  const bool active = ImGui::IsItemActive();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddCallback(disableBlend, nullptr);
  dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex)), origin,
               ImVec2(origin.x + size.x, origin.y + size.y), ImVec2(0, 1), ImVec2(1, 0));
  dl->AddCallback(enableBlend, nullptr);
  if (interactive && (hovered || active)) {
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 local(io.MousePos.x - origin.x, io.MousePos.y - origin.y);
    if (!handleMouse(local, size) && active) {
      if (ImGui::IsMouseDragging(ImGuiMouseButton_Left))
        orbit(io.MouseDelta.x, io.MouseDelta.y);
      else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle))
        pan(io.MouseDelta.x, io.MouseDelta.y);
    }
    if (hovered && io.MouseWheel != 0) zoom(std::pow(1.1, io.MouseWheel));
  }
  return hovered;
}

ImDrawCallback opaqueImageStart() {
  return disableBlend;
}

void imageOpaque(unsigned int texture, ImVec2 size, bool flipY) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddCallback(disableBlend, nullptr);
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture)), size, flipY ? ImVec2(0, 1) : ImVec2(0, 0),
               flipY ? ImVec2(1, 0) : ImVec2(1, 1));
  dl->AddCallback(enableBlend, nullptr);
}

}  // namespace cp::views
