// chromaplan-gui: the windowed workbench (GLFW + ImGui OpenGL2 renderer + VTK).
//
//   chromaplan-gui [WORLD] [--size WxH] [--script FILE] [--benchmark-frames N] [--no-ini]
//
// --script runs the test hook in script.hpp; --benchmark-frames plays N frames with
// all panels open (vsync off) and prints the median frame time.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "backend/render_context.hpp"
#include "imgui_session.hpp"
#include "script.hpp"
#include "workbench.hpp"

namespace {

struct Args {
  std::string world, script;
  int w = 1600, h = 900;
  int benchmark = 0;
  bool noIni = false;
};

void usage() {
  std::fprintf(stderr,
               "usage: chromaplan-gui [WORLD] [--size WxH] [--script FILE] [--benchmark-frames N] [--no-ini]\n");
}

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--script" && i + 1 < argc) {
      a.script = argv[++i];
    } else if (s == "--benchmark-frames" && i + 1 < argc) {
      a.benchmark = std::atoi(argv[++i]);
      if (a.benchmark <= 0) return false;
    } else if (s == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &a.w, &a.h) != 2 || a.w < 64 || a.h < 64) return false;
    } else if (s == "--no-ini") {
      a.noIni = true;
    } else if (!s.empty() && s[0] != '-' && a.world.empty()) {
      a.world = s;
    } else {
      return false;
    }
  }
  return true;
}

std::string defaultWorld() {
#ifdef CHROMAPLAN_SOURCE_DIR
  return std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json";
#else
  return "worlds/default.json";
#endif
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) {
    usage();
    return 2;
  }
  try {
    cp::views::ContextOptions co;
    co.width = a.w;
    co.height = a.h;
    co.title = "chromaplan workbench";
    co.vsync = a.benchmark == 0 && a.script.empty();
    auto ctx = cp::views::createGlfwContext(co);
    const bool scripted = !a.script.empty() || a.benchmark > 0;
    cp::views::ImGuiSession session(*ctx, a.noIni || scripted ? "" : cp::views::defaultImGuiIniPath(),
                                    ctx->contentScale());
    int rc = 0;
    {
      cp::views::Workbench wb;
      std::string err;
      const std::string world = a.world.empty() ? defaultWorld() : a.world;
      if (!wb.loadWorldFile(world, &err)) std::fprintf(stderr, "chromaplan-gui: %s\n", err.c_str());
      std::unique_ptr<cp::gui::Script> script;
      if (!a.script.empty()) script = std::make_unique<cp::gui::Script>(a.script);
      if (a.benchmark > 0) wb.setPlaying(true);

      auto* win = static_cast<GLFWwindow*>(ctx->nativeWindow());
      std::vector<double> frameMs;
      auto last = std::chrono::steady_clock::now();
      int frames = 0;
      while (true) {
        const auto t0 = std::chrono::steady_clock::now();
        ctx->pollEvents();
        if (ctx->shouldClose()) {
          glfwSetWindowShouldClose(win, GLFW_FALSE);
          wb.requestQuit();  // prompts if there are unsaved changes
        }
        if (wb.quitConfirmed()) break;
        std::string shot;
        if (script && !script->step(wb, shot)) {
          if (script->failed()) {
            std::fprintf(stderr, "chromaplan-gui: script: %s\n", script->error().c_str());
            rc = 1;
          }
          break;
        }
        const double dt = std::chrono::duration<double>(t0 - last).count();
        last = t0;
        wb.advance(a.benchmark > 0 || script ? 1.0 / 30.0 : dt);
        if (a.benchmark > 0 && !wb.playing()) {  // loop the run while benchmarking
          wb.setFrame(0);
          wb.setPlaying(true);
        }
        session.beginFrame();
        wb.drawFrame();
        session.endFrame();
        if (!shot.empty()) {
          cp::views::writePngAtomic(ctx->readPixels(), shot);
          std::printf("screenshot %s\n", shot.c_str());
        }
        ctx->swapBuffers();
        ++frames;
        if (a.benchmark > 0) {
          frameMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
          if (frames >= a.benchmark) break;
        }
      }
      if (a.benchmark > 0 && !frameMs.empty()) {
        // Skip warm-up frames (shader compilation, first uploads) when there are enough.
        std::vector<double> v(frameMs.begin() + std::min<size_t>(frameMs.size() / 10, 10), frameMs.end());
        std::sort(v.begin(), v.end());
        const double med = v[v.size() / 2], p90 = v[std::min(v.size() - 1, v.size() * 9 / 10)];
        std::printf("benchmark: %zu frames at %dx%d (all panels): median %.2f ms (%.1f fps), p90 %.2f ms\n",
                    v.size(), ctx->framebufferWidth(), ctx->framebufferHeight(), med, 1000.0 / med, p90);
      }
    }
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chromaplan-gui: %s\n", e.what());
    return 1;
  }
}
