// A VTK scene rendered into a texture on the application's own GL context:
// vtkGenericOpenGLRenderWindow::InitializeFromCurrentContext(), off-screen, no blit;
// the display framebuffer's color attachment is shown with ImGui::Image.
// Works identically on the GLFW and OSMesa contexts (see backend/render_context.hpp).
#pragma once

#include <imgui.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include <vector>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

class vtkCamera;

namespace cp::views {

// Rendering on demand (as F3D and ParaView do): render() draws the scene again only when
// something it shows changed since the last render - the image size, the camera (by value),
// or the modification time of the renderer, its list of props, or any actor, its property,
// mapper or mapper input. Otherwise the texture of the last render is returned as it is.
class VtkTextureView {
 public:
  VtkTextureView();
  virtual ~VtkTextureView();
  VtkTextureView(const VtkTextureView&) = delete;
  VtkTextureView& operator=(const VtkTextureView&) = delete;

  // The scene at w x h pixels, rendered if it changed (above); returns the GL texture name holding it.
  unsigned int render(int w, int h);
  // How often this view has rendered (the idle-frame test reads it). With
  // drawEveryFrame() (redraw.hpp) it renders at every call, as before.
  long renderCount() const { return renders_; }
  // Lays out an ImGui image of `size`, renders into it and, if `interactive`, turns
  // mouse drags into camera motion (left: orbit, right/middle: pan, wheel: zoom).
  // Returns true if the image is hovered.
  bool drawImGui(ImVec2 size, bool interactive);

  vtkRenderer* renderer() const { return ren_; }
  vtkCamera* camera() const;
  int width() const { return w_; }
  int height() const { return h_; }
  // World point -> pixel in the last rendered image (top-left origin).
  Eigen::Vector2d worldToImage(const Eigen::Vector3d& p) const;

  virtual void orbit(double dxPixels, double dyPixels);
  virtual void pan(double dxPixels, double dyPixels);
  virtual void zoom(double factor);

 protected:
  // Called before every render, with the size about to be rendered.
  virtual void updateScene(int /*w*/, int /*h*/) {}
  // Lets a subclass handle mouse input itself (e.g. dragging objects). Return true to
  // swallow the default camera interaction for this frame.
  virtual bool handleMouse(ImVec2 /*imagePos*/, ImVec2 /*imageSize*/) { return false; }

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> win_;
  vtkSmartPointer<vtkRenderer> ren_;

 private:
  // What a render depends on: the camera's parameters and the newest modification time.
  std::vector<double> sceneStamp() const;

  bool initialized_ = false;
  int w_ = 0, h_ = 0;
  unsigned int tex_ = 0;
  long renders_ = 0;
  std::vector<double> stamp_;  // sceneStamp() right after the last render
};

// Draws a GL texture with ImGui with blending disabled (VTK's alpha channel is not
// meaningful for compositing). uv flipped: GL textures are bottom-up.
void imageOpaque(unsigned int texture, ImVec2 size, bool flipY = true);
// The draw callback that precedes every such image (it turns blending off): the partial
// redraw knows by it that nothing drawn earlier shows through the image.
ImDrawCallback opaqueImageStart();

}  // namespace cp::views
