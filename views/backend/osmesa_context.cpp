// OSMesa off-screen RenderContext: a GL 4.5 compatibility context rendering into
// a client-memory RGBA buffer; no X server, no GPU. Used by chromaplan-snapshot.
#include <GL/osmesa.h>

#include <imgui.h>

#include <stdexcept>
#include <vector>

#include "chromaplan/views/backend/render_context.hpp"

namespace cp::views {
namespace {

class OsmesaContext final : public RenderContext {
 public:
  explicit OsmesaContext(const ContextOptions& opt) : w_(opt.width), h_(opt.height) {
    if (w_ <= 0 || h_ <= 0 || w_ > 8192 || h_ > 8192) throw std::runtime_error("osmesa: bad size");
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           2,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesaCreateContextAttribs failed");
    buffer_.resize(static_cast<size_t>(w_) * h_ * 4);
    makeCurrent();
  }
  ~OsmesaContext() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }
  const char* name() const override { return "osmesa"; }
  bool headless() const override { return true; }
  void makeCurrent() override {
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w_, h_))
      throw std::runtime_error("OSMesaMakeCurrent failed");
    OSMesaPixelStore(OSMESA_Y_UP, 1);
  }
  void initImGuiPlatform() override {
    ImGuiIO& io = ImGui::GetIO();
    io.BackendPlatformName = "chromaplan_osmesa";
  }
  void shutdownImGuiPlatform() override {}
  void newImGuiFrame() override {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(w_), static_cast<float>(h_));
    io.DisplayFramebufferScale = ImVec2(1, 1);
    io.DeltaTime = 1.0f / 60.0f;  // fixed: snapshots must not depend on wall time
  }
  void pollEvents() override {}
  bool shouldClose() const override { return close_; }
  void requestClose() override { close_ = true; }
  void swapBuffers() override { glFinish(); }
  int framebufferWidth() const override { return w_; }
  int framebufferHeight() const override { return h_; }
  float contentScale() const override { return 1.0f; }

 private:
  int w_, h_;
  OSMesaContext ctx_ = nullptr;
  std::vector<uint8_t> buffer_;
  bool close_ = false;
};

}  // namespace

std::unique_ptr<RenderContext> createOsmesaContext(const ContextOptions& opt) {
  return std::make_unique<OsmesaContext>(opt);
}

}  // namespace cp::views
