// GLFW window RenderContext for a real display (chromaplan-gui). Links libGL
// normally; nothing here knows about OSMesa.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "chromaplan/views/asset_paths.hpp"
#include "chromaplan/views/backend/render_context.hpp"

// Last: Xlib's macros (None, Status, Bool, ...) must not meet the headers above.
#include <GL/glx.h>
// From glfw3native.h, which needs the Xrandr headers for nothing used here.
extern "C" {
Display* glfwGetX11Display(void);
Window glfwGetX11Window(GLFWwindow* window);
GLXWindow glfwGetGLXWindow(GLFWwindow* window);
}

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
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);  // shown once clamped to the screen
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    win_ = glfwCreateWindow(opt.width, opt.height, opt.title.c_str(), nullptr, nullptr);
    if (!win_) {
      glfwTerminate();
      throw std::runtime_error("glfwCreateWindow failed");
    }
    clampToWorkArea();
    setIcon();
    // The ImGui backend installs no refresh callback and does not use the user pointer.
    glfwSetWindowUserPointer(win_, this);
    glfwSetWindowRefreshCallback(
        win_, [](GLFWwindow* w) { static_cast<GlfwContext*>(glfwGetWindowUserPointer(w))->damaged_ = true; });
    if (opt.visible) glfwShowWindow(win_);
    glfwMakeContextCurrent(win_);
    glfwSwapInterval(opt.vsync ? 1 : 0);
    vsync_ = opt.vsync;
    // GLX_MESA_copy_sub_buffer (Mesa's drivers, llvmpipe included): present a frame's
    // changed rectangles only. glfwExtensionSupported also searches the GLX extensions.
    if (glfwExtensionSupported("GLX_MESA_copy_sub_buffer") && glfwGetX11Display() && glfwGetGLXWindow(win_))
      copySubBuffer_ = reinterpret_cast<CopySubBuffer>(glfwGetProcAddress("glXCopySubBufferMESA"));
  }
  ~GlfwContext() override {
    if (win_) glfwDestroyWindow(win_);
    glfwTerminate();
  }
  const char* name() const override { return "glfw"; }
  bool headless() const override { return false; }
  void makeCurrent() override { glfwMakeContextCurrent(win_); }
  void initImGuiPlatform() override {
    ImGui_ImplGlfw_InitForOpenGL(win_, true);
    // In front of the backend's key callback (it chains to none: ours was not set before).
    glfwSetKeyCallback(win_, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
      static_cast<GlfwContext*>(glfwGetWindowUserPointer(w))->onKey(key, scancode, action, mods);
    });
  }
  void shutdownImGuiPlatform() override { ImGui_ImplGlfw_Shutdown(); }
  void newImGuiFrame() override { ImGui_ImplGlfw_NewFrame(); }
  void pollEvents() override {
    releaseDeferredKeys();
    glfwPollEvents();
  }
  void waitEvents(double seconds) override {
    releaseDeferredKeys();
    glfwWaitEventsTimeout(seconds);
  }
  bool takeDamage() override { return std::exchange(damaged_, false); }
  bool shouldClose() const override { return glfwWindowShouldClose(win_); }
  void requestClose() override { glfwSetWindowShouldClose(win_, GLFW_TRUE); }
  void swapBuffers() override { glfwSwapBuffers(win_); }
  bool canPresentRegions() const override { return copySubBuffer_ != nullptr; }
  void presentRegions(const std::vector<PixelRect>& rects) override {
    Display* d = glfwGetX11Display();
    const GLXWindow w = glfwGetGLXWindow(win_);
    const int h = framebufferHeight();
    for (const PixelRect& r : rects)
      if (!r.empty()) copySubBuffer_(d, w, r.x0, h - r.y1, r.x1 - r.x0, r.y1 - r.y0);  // GL's bottom-left origin
    // No swap, so no wait for the display's refresh: pace it here as the swap interval would.
    if (vsync_) {
      const auto next = lastPresent_ + std::chrono::microseconds(16667);
      if (std::chrono::steady_clock::now() < next) std::this_thread::sleep_until(next);
      lastPresent_ = std::chrono::steady_clock::now();
    }
  }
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
  RgbaImage readWindow() const override {
    glFinish();
    Display* d = glfwGetX11Display();
    XSync(d, False);
    // A window partly off the screen cannot be read (BadMatch): report it, do not exit.
    static bool failed;
    failed = false;
    auto* previous = XSetErrorHandler([](Display*, XErrorEvent*) {
      failed = true;
      return 0;
    });
    XImage* im = XGetImage(d, glfwGetX11Window(win_), 0, 0, static_cast<unsigned>(framebufferWidth()),
                           static_cast<unsigned>(framebufferHeight()), AllPlanes, ZPixmap);
    XSync(d, False);
    XSetErrorHandler(previous);
    if (!im || failed) {
      if (im) XDestroyImage(im);
      throw std::runtime_error("cannot read the window's pixels (XGetImage)");
    }
    RgbaImage img;
    img.width = im->width;
    img.height = im->height;
    img.pixels.resize(static_cast<size_t>(img.width) * img.height * 4);
    // A channel from its mask: shifted down to the mask's lowest bit, 8 bits wide.
    auto channel = [](unsigned long px, unsigned long mask) {
      if (!mask) return uint8_t{0};
      int shift = 0;
      while (!((mask >> shift) & 1)) ++shift;
      return static_cast<uint8_t>(((px & mask) >> shift) & 0xff);
    };
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const unsigned long px = XGetPixel(im, x, y);
        uint8_t* o = &img.pixels[(static_cast<size_t>(y) * img.width + x) * 4];
        o[0] = channel(px, im->red_mask);
        o[1] = channel(px, im->green_mask);
        o[2] = channel(px, im->blue_mask);
        o[3] = 255;
      }
    XDestroyImage(im);
    return img;
  }
  int windowIconCount() const override { return iconSizes_; }
  void injectKey(int key, bool down) override {
    if (down)
      held_.insert(key);
    else
      held_.erase(key);
    int mods = 0;
    for (const int k : held_) {
      if (k == GLFW_KEY_LEFT_CONTROL || k == GLFW_KEY_RIGHT_CONTROL) mods |= GLFW_MOD_CONTROL;
      if (k == GLFW_KEY_LEFT_SHIFT || k == GLFW_KEY_RIGHT_SHIFT) mods |= GLFW_MOD_SHIFT;
      if (k == GLFW_KEY_LEFT_ALT || k == GLFW_KEY_RIGHT_ALT) mods |= GLFW_MOD_ALT;
    }
    ImGui_ImplGlfw_KeyCallback(win_, key, 0, down ? GLFW_PRESS : GLFW_RELEASE, mods);
  }
  void injectClick(double x, double y) override {
    ImGui_ImplGlfw_CursorEnterCallback(win_, GLFW_TRUE);  // the backend reads the pointer of an entered window
    glfwSetCursorPos(win_, x, y);
    ImGui_ImplGlfw_MouseButtonCallback(win_, GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS, 0);
  }

 private:
  using CopySubBuffer = void (*)(Display*, GLXDrawable, int, int, int, int);
  CopySubBuffer copySubBuffer_ = nullptr;
  bool vsync_ = true;
  std::chrono::steady_clock::time_point lastPresent_{};
  // ImGui 1.86's GLFW backend keeps only whether a key is down (io.KeysDown), no queue of
  // events: a key pressed and released within one poll, as xdotool and fast typists do
  // (a few ms apart), was never seen down by a frame, so Ctrl+R opened nothing and Ctrl+Q
  // did not quit. Releases that follow a press in the same poll wait for the next poll:
  // one frame sees every key of the chord down.
  void onKey(int key, int scancode, int action, int mods) {
    const auto deferred = std::find_if(deferred_.begin(), deferred_.end(), [&](const Key& k) { return k.key == key; });
    // Every release after a press in the same poll waits, in order: xdotool's Ctrl+R is Ctrl
    // down, R down, Ctrl up, R up, and the frame that sees R down must see Ctrl down too.
    if (action == GLFW_RELEASE && (!pressedThisPoll_.empty() || !deferred_.empty())) {
      if (deferred == deferred_.end()) deferred_.push_back({key, scancode, mods});
      return;
    }
    if (action == GLFW_PRESS) {
      pressedThisPoll_.insert(key);
      if (deferred != deferred_.end()) {  // pressed again before its release was delivered: still down
        deferred_.erase(deferred);
        return;
      }
    }
    ImGui_ImplGlfw_KeyCallback(win_, key, scancode, action, mods);
  }
  void releaseDeferredKeys() {
    pressedThisPoll_.clear();
    const std::vector<Key> keys = std::exchange(deferred_, {});
    for (const Key& k : keys) ImGui_ImplGlfw_KeyCallback(win_, k.key, k.scancode, GLFW_RELEASE, k.mods);
    if (!keys.empty()) damaged_ = true;  // the next frame must run, to see the release
  }

  // GLFW_SCALE_TO_MONITOR multiplies the requested size by the content scale: 1600x900 at
  // 2x asks for 3200x1800 screen pixels, more than a 1600x900 screen. Fit the window,
  // decorations included, into the primary monitor's work area (without panels and docks).
  void clampToWorkArea() {
    GLFWmonitor* m = glfwGetPrimaryMonitor();
    if (!m) return;
    int wx = 0, wy = 0, ww = 0, wh = 0;
    glfwGetMonitorWorkarea(m, &wx, &wy, &ww, &wh);
    if (ww <= 0 || wh <= 0) return;
    int left = 0, top = 0, right = 0, bottom = 0, w = 0, h = 0;
    glfwGetWindowFrameSize(win_, &left, &top, &right, &bottom);
    glfwGetWindowSize(win_, &w, &h);
    const int maxW = std::max(64, ww - left - right), maxH = std::max(64, wh - top - bottom);
    if (w <= maxW && h <= maxH) return;
    glfwSetWindowSize(win_, std::min(w, maxW), std::min(h, maxH));
    glfwSetWindowPos(win_, wx + left, wy + top);
  }

  // assets/icons/chromaplan-N.png (drawn by assets/icons/make_icon.py), every size found:
  // the window manager picks the one closest to what it shows. None found: GLFW's default.
  void setIcon() {
    std::vector<cv::Mat> rgba;
    for (const int n : {16, 32, 48, 64, 128, 256}) {
      const std::string path = assetPath("icons/chromaplan-" + std::to_string(n) + ".png");
      if (path.empty()) continue;
      cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
      if (m.empty() || m.type() != CV_8UC4) continue;
      cv::cvtColor(m, m, cv::COLOR_BGRA2RGBA);
      rgba.push_back(m);
    }
    if (rgba.empty()) {
      std::fprintf(stderr, "chromaplan: no window icon under %s/assets/icons\n", dataDir().c_str());
      return;
    }
    std::vector<GLFWimage> images;
    for (cv::Mat& m : rgba) images.push_back(GLFWimage{m.cols, m.rows, m.data});
    glfwSetWindowIcon(win_, static_cast<int>(images.size()), images.data());
    iconSizes_ = static_cast<int>(images.size());
  }

  std::set<int> held_;
  struct Key {
    int key, scancode, mods;
  };
  std::vector<Key> deferred_;      // releases held back until the next poll (onKey)
  std::set<int> pressedThisPoll_;  // keys pressed since the last poll began
  GLFWwindow* win_ = nullptr;
  int iconSizes_ = 0;
  bool damaged_ = true;
};

}  // namespace

std::unique_ptr<RenderContext> createGlfwContext(const ContextOptions& opt) {
  return std::make_unique<GlfwContext>(opt);
}

}  // namespace cp::views
