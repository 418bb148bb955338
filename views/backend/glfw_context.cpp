// GLFW window RenderContext for a real display (chromaplan-gui). Links libGL
// normally; nothing here knows about OSMesa.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <cstdio>
#include <stdexcept>

#include "chromaplan/views/backend/render_context.hpp"

namespace cp::views {
namespace {

void glfwError(int code, const char* msg) {
  std::fprintf(stderr, "glfw error %d: %s\n", code, msg);
}

class GlfwContext final : public RenderContext {
 public:
  explicit GlfwContext(const ContextOptions& opt) {
    glfwSetErrorCallback(glfwError);
    if (!glfwInit()) throw std::runtime_error("glfwInit failed (no display?)");
    // No version hint on purpose: asking GLX for "3.2, any profile" yields a *core*
    // profile on Mesa, where ImGui's fixed-function OpenGL2 renderer fails with
    // GL_INVALID_OPERATION. The default request gets the driver's highest
    // compatibility profile (4.5 on llvmpipe), which VTK (needs 3.2) is happy with.
    glfwWindowHint(GLFW_VISIBLE, opt.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    win_ = glfwCreateWindow(opt.width, opt.height, opt.title.c_str(), nullptr, nullptr);
    if (!win_) {
      glfwTerminate();
      throw std::runtime_error("glfwCreateWindow failed");
    }
    glfwMakeContextCurrent(win_);
    glfwSwapInterval(opt.vsync ? 1 : 0);
  }
  ~GlfwContext() override {
    if (win_) glfwDestroyWindow(win_);
    glfwTerminate();
  }
  const char* name() const override { return "glfw"; }
  bool headless() const override { return false; }
  void makeCurrent() override { glfwMakeContextCurrent(win_); }
  void initImGuiPlatform() override { ImGui_ImplGlfw_InitForOpenGL(win_, true); }
  void shutdownImGuiPlatform() override { ImGui_ImplGlfw_Shutdown(); }
  void newImGuiFrame() override { ImGui_ImplGlfw_NewFrame(); }
  void pollEvents() override { glfwPollEvents(); }
  bool shouldClose() const override { return glfwWindowShouldClose(win_); }
  void requestClose() override { glfwSetWindowShouldClose(win_, GLFW_TRUE); }
  void swapBuffers() override { glfwSwapBuffers(win_); }
  int framebufferWidth() const override {
    int w, h;
    glfwGetFramebufferSize(win_, &w, &h);
    return w;
  }
  int framebufferHeight() const override {
    int w, h;
    glfwGetFramebufferSize(win_, &w, &h);
    return h;
  }
  float contentScale() const override {
    float sx = 1, sy = 1;
    glfwGetWindowContentScale(win_, &sx, &sy);
    return sx > 0 ? sx : 1.0f;
  }
  void* nativeWindow() const override { return win_; }

 private:
  GLFWwindow* win_ = nullptr;
};

}  // namespace

std::unique_ptr<RenderContext> createGlfwContext(const ContextOptions& opt) {
  return std::make_unique<GlfwContext>(opt);
}

}  // namespace cp::views
