// One interface over the two places chromaplan draws into (Polyscope-style):
//   - a GLFW window on a real display (chromaplan-gui), and
//   - an OSMesa off-screen buffer with no X server at all (chromaplan-snapshot).
// Everything above this interface (VTK views, ImGui panels, the Workbench) only
// assumes "a compatibility-profile GL context is current" and is identical in both.
//
// ImGui renderer: both backends use ImGui's OpenGL2 renderer. The OpenGL3 renderer
// in Debian's libimgui.a carries its own loader that dlopens libGL, which fails
// under OSMesa; using GL2 everywhere keeps windowed and headless pixels alike.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace cp::views {

struct ContextOptions {
  int width = 1600, height = 900;  // framebuffer size in pixels
  std::string title = "chromaplan";
  bool visible = true;  // GLFW only
  bool vsync = true;    // GLFW only
};

// A rectangle in framebuffer pixels, top-left origin, [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long area() const { return empty() ? 0 : static_cast<long>(x1 - x0) * (y1 - y0); }
  bool operator==(const PixelRect& o) const { return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1; }
};

// An RGBA8 image, rows top to bottom.
struct RgbaImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
};

class RenderContext {
 public:
  virtual ~RenderContext() = default;
  virtual const char* name() const = 0;  // "glfw" / "osmesa"
  virtual bool headless() const = 0;
  virtual void makeCurrent() = 0;
  // Platform side of ImGui (input, display size, time). The renderer side
  // (OpenGL2) is set up by the caller, see imgui_setup.hpp.
  virtual void initImGuiPlatform() = 0;
  virtual void shutdownImGuiPlatform() = 0;
  virtual void newImGuiFrame() = 0;  // call before ImGui::NewFrame()
  virtual void pollEvents() = 0;
  // Waits up to `seconds` for an event, then handles what came (an idle GUI sleeps here).
  virtual void waitEvents(double /*seconds*/) { pollEvents(); }
  // The window system asked for the window to be redrawn (uncovered, resized) since the
  // last call: the next frame must be drawn even if it looks the same.
  virtual bool takeDamage() { return false; }
  virtual bool shouldClose() const = 0;
  virtual void requestClose() = 0;
  virtual void swapBuffers() = 0;  // no-op off-screen (glFinish)
  // Whether presentRegions can show parts of the back buffer in the window without a swap.
  virtual bool canPresentRegions() const { return false; }
  // Copies these rectangles of the back buffer to the window and leaves the back buffer as
  // it is (GLX_MESA_copy_sub_buffer), so a frame that changed a third of the window costs a
  // third of the copy; with vsync asked for, at most one call per refresh interval.
  // Only where canPresentRegions().
  virtual void presentRegions(const std::vector<PixelRect>& /*rects*/) {}
  virtual int framebufferWidth() const = 0;
  virtual int framebufferHeight() const = 0;
  // Monitor content scale (HiDPI); 1 off-screen.
  virtual float contentScale() const = 0;
  // Sizes of the window icon set on the window (assets/icons); 0 off-screen or without one.
  virtual int windowIconCount() const { return 0; }
  // Native window handle (GLFWwindow*) or nullptr.
  virtual void* nativeWindow() const { return nullptr; }
  // A key press or release (GLFW key code) delivered to ImGui as the window's key callback
  // would deliver it, modifiers from the modifier keys held; the --script test's keyboard.
  // Off-screen there is no keyboard: ignored.
  virtual void injectKey(int /*key*/, bool /*down*/) {}
  // A left click at (x, y) in window coordinates: the pointer moves there and the button
  // goes down for the next frame, up after it (the backend reads the real button state).
  virtual void injectClick(double /*x*/, double /*y*/) {}

  // Reads the default framebuffer's back buffer (glReadPixels), flipped to top-down.
  RgbaImage readPixels() const;
  // What the window system shows in the window now (X11: XGetImage), which after
  // presentRegions differs from the back buffer if a rectangle was left out; readPixels()
  // where there is no window. Throws std::runtime_error if it cannot be read.
  virtual RgbaImage readWindow() const { return readPixels(); }
};

// Implemented in chromaplan_views_glfw (backend/glfw_context.cpp). Throws std::runtime_error.
std::unique_ptr<RenderContext> createGlfwContext(const ContextOptions& opt);
// Implemented in chromaplan_views_osmesa (backend/osmesa_context.cpp). Only usable in a
// binary that also links app/gui/osmesa_glx_overrides.cpp (VTK's GLEW needs them).
std::unique_ptr<RenderContext> createOsmesaContext(const ContextOptions& opt);

// Writes an RGBA image as PNG atomically (temp file in the same directory + rename).
void writePngAtomic(const RgbaImage& img, const std::string& path);

}  // namespace cp::views
