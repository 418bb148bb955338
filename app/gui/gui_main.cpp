// chromaplan-gui: the windowed workbench (GLFW + ImGui OpenGL2 renderer + VTK).
//
//   chromaplan-gui [WORLD | LOG.cplog] [--world WORLD] [--seed N] [--no-run]
//                  [--camera DEVICE|VIDEO|IMAGES] [--map FILE.cpmap]
//                  [--size WxH] [--ui-scale S] [--script FILE] [--benchmark-frames N]
//                  [--no-ini | --ini FILE]
//
// A WORLD starts a learning run (seed 1 unless --seed) on a worker thread; a LOG is
// replayed through the planner (its world found via the log's metadata or --world).
// --camera shows a live/video/image-folder stream, segmented with --map if given.
// --script runs the test hook in script.hpp; --benchmark-frames N measures N frames of a
// real run with all panels open (vsync off) in each of four modes - playing or idle, VTK
// views rendered on demand or every frame as before - and prints median and p90 (frame_benchmark.hpp).
// --ui-scale sets the font and widget scale (saved in the ini file, as View > UI scale).
// A WORLD that cannot be loaded leaves the app open with the error in a modal.
// --camera and/or --map without a WORLD load no world: the panels show the map's colors
// and the images, no field.
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/views/backend/render_context.hpp"
#include "chromaplan/views/imgui_session.hpp"
#include "chromaplan/views/run/camera_stream.hpp"
#include "chromaplan/views/vtk/colorspace_view.hpp"
#include "chromaplan/views/vtk/field3d_view.hpp"
#include "chromaplan/views/workbench.hpp"
#include "common/args.hpp"
#include "frame_benchmark.hpp"
#include "gui_common.hpp"
#include "script.hpp"

namespace {

struct Options {
  std::string world, script, worldOpt, camera, map;
  cp::cli::Size2 size{1600, 900};
  std::string ini;
  long benchmark = 0;
  double uiScale = 0;  // 0: the ini file's, else the monitor's
  uint64_t seed = 1;
  bool noIni = false, noRun = false, help = false;
};

const char kUsage[] =
    "usage: chromaplan-gui [WORLD | LOG.cplog] [--world WORLD] [--seed N] [--no-run]\n"
    "                      [--camera DEVICE|VIDEO|IMAGES] [--map FILE.cpmap]\n"
    "                      [--size WxH] [--ui-scale S] [--script FILE] [--benchmark-frames N]\n"
    "                      [--no-ini | --ini FILE]\n";

cp::views::RgbaImage crop(const cp::views::RgbaImage& img, const cp::views::ScreenshotRequest& r) {
  if (r.w <= 0 || r.h <= 0) return img;
  const int x0 = std::clamp(r.x, 0, img.width), y0 = std::clamp(r.y, 0, img.height);
  const int x1 = std::clamp(r.x + r.w, 0, img.width), y1 = std::clamp(r.y + r.h, 0, img.height);
  cp::views::RgbaImage out;
  out.width = std::max(1, x1 - x0);
  out.height = std::max(1, y1 - y0);
  out.pixels.assign(static_cast<size_t>(out.width) * out.height * 4, 0);
  for (int y = y0; y < y1; ++y)
    std::copy_n(&img.pixels[(static_cast<size_t>(y) * img.width + x0) * 4], static_cast<size_t>(x1 - x0) * 4,
                &out.pixels[static_cast<size_t>(y - y0) * out.width * 4]);
  return out;
}

// Throws cp::cli::UsageError (exit 2) naming the bad option.
Options parse(int argc, char** argv) {
  const cp::cli::Args args(std::vector<std::string>(argv + 1, argv + argc),
                           {"script", "benchmark-frames", "size", "world", "camera", "map", "seed", "ui-scale", "ini"},
                           {"no-ini", "no-run"});
  Options o;
  o.help = args.wantsHelp();
  if (o.help) return o;
  const auto& pos = args.positional();
  if (pos.size() > 1)
    throw cp::cli::UsageError("expected at most one WORLD or LOG, got '" + pos[0] + "' and '" + pos[1] + "'");
  if (!pos.empty()) o.world = pos[0];
  o.script = args.getOr("script", "");
  o.worldOpt = args.getOr("world", "");
  o.camera = args.getOr("camera", "");
  o.map = args.getOr("map", "");
  o.seed = args.getU64("seed", o.seed);
  o.size = args.getSize("size", o.size, 64, 16384);
  o.benchmark = args.getInt("benchmark-frames", 0);
  if (args.has("benchmark-frames") && o.benchmark <= 0)
    throw cp::cli::UsageError("option --benchmark-frames expects a positive integer, got '" +
                              *args.get("benchmark-frames") + "'");
  o.noIni = args.has("no-ini");
  o.ini = args.getOr("ini", "");
  if (o.noIni && !o.ini.empty()) throw cp::cli::UsageError("options --no-ini and --ini exclude each other");
  if (args.has("ui-scale")) {
    o.uiScale = args.getDouble("ui-scale", 1.0);
    if (!(o.uiScale >= cp::views::ImGuiSession::kMinUiScale && o.uiScale <= cp::views::ImGuiSession::kMaxUiScale))
      throw cp::cli::UsageError("option --ui-scale expects a number from 0.5 to 4, got '" + *args.get("ui-scale") +
                                "'");
  }
  o.noRun = args.has("no-run");
  return o;
}

std::string defaultWorld() {
  return cp::gui::dataDir() + "/worlds/default.json";
}

}  // namespace

int main(int argc, char** argv) {
  Options a;
  if (const auto rc = cp::cli::handleArguments("chromaplan-gui", kUsage, [&] {
        a = parse(argc, argv);
        return !a.help;
      }))
    return *rc;
  try {
    cp::views::ContextOptions co = cp::gui::contextOfSize(a.size);
    co.title = "chromaplan workbench";
    co.vsync = a.benchmark == 0 && a.script.empty();
    auto ctx = cp::views::createGlfwContext(co);
    const bool scripted = !a.script.empty() || a.benchmark > 0;
    // Scripted runs use no ini file unless given one (--ini), so their layout is the default.
    const std::string ini = !a.ini.empty() ? a.ini : a.noIni || scripted ? "" : cp::views::defaultImGuiIniPath();
    cp::views::ImGuiSession session(*ctx, ini, ctx->contentScale());
    if (a.uiScale > 0) session.setUiScale(static_cast<float>(a.uiScale));
    session.setPartialRedraw(true);  // only what changed is drawn again (frame_damage.hpp)
    int rc = 0;
    {
      // First-use placement of the panels (imgui.ini, once written, wins): assets/layout.
      cp::views::WorkbenchOptions wo;
      if (const std::string layout = cp::views::assetPath("layout/default.ini"); layout.empty()) {
        std::fprintf(stderr, "chromaplan-gui: no %s/assets/layout/default.ini; using the built-in layout\n",
                     cp::views::dataDir().c_str());
      } else {
        try {
          wo.rects = cp::views::readLayoutFile(layout);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "chromaplan-gui: %s; using the built-in layout\n", e.what());
        }
      }
      cp::views::Workbench wb(wo);
      // Recent files and tiling from the ini file; every change goes back to the session.
      wb.applySettings(session.appSettings());
      wb.onSettings = [&session](const std::vector<std::string>& lines) { session.setAppSettings(lines); };
      std::string err;
      const bool log = cp::gui::isRunLog(a.world);
      // --camera or --map without a world shows only what was given: no default field.
      const bool noWorld = a.world.empty() && a.worldOpt.empty() && (!a.camera.empty() || !a.map.empty());
      std::string world = a.world.empty() ? (a.worldOpt.empty() ? defaultWorld() : a.worldOpt) : a.world;
      if (log) world = cp::views::findWorldForLog(a.world, a.worldOpt, {".", cp::gui::dataDir()});
      // On failure the Workbench shows the error in a modal; there is no world to run.
      const bool loaded = !noWorld && wb.loadWorldFile(world, &err);
      if (!loaded && !noWorld) std::fprintf(stderr, "chromaplan-gui: %s\n", err.c_str());
      if (!a.map.empty()) wb.setMapBundle(std::make_shared<cp::color::MapBundle>(cp::color::loadCpmap(a.map)));
      if (noWorld) {
        wb.showWithoutWorld(wb.mapBundle());
        if (!a.map.empty()) wb.setExportDir(cp::views::Workbench::exportDirFor(a.map));
      }
      if (!a.camera.empty()) wb.setCameraStream(std::make_unique<cp::views::CameraStream>(a.camera, wb.mapBundle()));
      wb.player().request().seed = a.seed;
      std::unique_ptr<cp::gui::Script> script;
      if (!a.script.empty()) {
        script = std::make_unique<cp::gui::Script>(a.script);
        script->attach(*ctx, session);
      }
      if (loaded && log) {
        wb.startReplay(a.world);
      } else if (loaded && a.camera.empty() && !a.noRun && (!script || a.benchmark > 0)) {
        wb.startLearningRun(wb.player().request());  // on the worker thread; the GUI stays responsive
      }
      // Worlds opened later (File > Open) start their own run, except in scripted/camera modes.
      wb.setAutoRun(!script && a.benchmark == 0 && a.camera.empty() && !a.noRun);
      if (a.benchmark > 0) {  // measure with the real run loaded
        wb.player().job().wait();
        wb.pollJob();
        if (!wb.timeline())
          std::fprintf(stderr, "chromaplan-gui: benchmark without a run: %s\n", wb.statusMessage.c_str());
      }
      std::optional<cp::gui::FrameBenchmark> bench;
      if (a.benchmark > 0) bench.emplace(a.benchmark);
      auto vtkRenders = [&] { return wb.field().renderCount() + wb.colorSpace().renderCount(); };

      auto* win = static_cast<GLFWwindow*>(ctx->nativeWindow());
      auto last = std::chrono::steady_clock::now();
      bool drew = true;
      while (true) {
        const auto t0 = std::chrono::steady_clock::now();
        const double cpu0 = bench ? cp::gui::FrameBenchmark::cpuNow() : 0.0;
        // Nothing changed in the last frame: sleep until an event or a 60 Hz tick (a playing
        // run, a finished job) instead of spinning. Scripted and benchmark runs never wait.
        if (drew || scripted)
          ctx->pollEvents();
        else
          ctx->waitEvents(1.0 / 60.0);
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
        if (bench) bench->beginFrame(wb.player());
        const long rendersBefore = vtkRenders();
        wb.player().advance(a.benchmark > 0 || script ? 1.0 / 30.0 : dt);
        if (auto s = wb.takeUiScaleRequest()) session.setUiScale(*s);
        session.beginFrame();
        wb.setUiScale(session.uiScale());
        wb.drawFrame();
        auto req = wb.takeScreenshotRequest();
        drew = session.endFrame(!shot.empty() || req.has_value());  // a screenshot reads this frame back
        if (!shot.empty()) {
          cp::views::writePngAtomic(ctx->readPixels(), shot);
          std::printf("screenshot %s\n", shot.c_str());
        }
        if (req) {
          try {
            cp::views::writePngAtomic(crop(ctx->readPixels(), *req), req->path);
            wb.statusMessage = "wrote " + req->path;
          } catch (const std::exception& e) {
            wb.statusMessage = std::string("snapshot failed: ") + e.what();
          }
        }
        if (drew && !(script && script->takeSkipPresent())) session.present();
        if (bench &&
            !bench->endFrame(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(),
                             cp::gui::FrameBenchmark::cpuNow() - cpu0, vtkRenders() - rendersBefore, drew,
                             session.lastRedrawShare()))
          break;
      }
      if (bench) bench->print(ctx->framebufferWidth(), ctx->framebufferHeight());
    }
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chromaplan-gui: %s\n", e.what());
    return 1;
  }
}
