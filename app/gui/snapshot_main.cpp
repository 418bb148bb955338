// chromaplan-snapshot: renders the GUI's panels/views headlessly (OSMesa, no X
// server) and writes a PNG atomically. Deterministic: fixed layout, no imgui.ini,
// fixed frame time, no wall-clock text, and a run is a pure function of (world, seed).
//
//   chromaplan-snapshot WORLD|LOG [--at TIME | --after-color C | --learning C | --end | --frame N]
//                       [--view all|field|camera|colorspace|editor|run|export] [--size WxH]
//                       [--seed N] [--illumination NAME] [--no-recovery] [--no-run]
//                       [--world WORLD] [--top-down] [--select ID] [--select-color C] [--export DIR] [--map-slice Y]
//                       --out FILE.png
//
// WORLD: runs the learning (seed 1 unless --seed) synchronously and shows the chosen
// frame of the RecordedRun. --after-color C: the first frame after C's turn ended;
// --learning C: the first frame whose pixels were learnt for C (camera overlays). LOG (*.cplog): replays it through the
// planner (its world from the log metadata, or --world). Without a frame option: frame 0. --no-run renders the world
// alone (editor snapshots). --export DIR writes the color-map exports of the chosen frame into DIR first (as the Export
// panel's button does).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "chromaplan/views/backend/render_context.hpp"
#include "chromaplan/views/imgui_session.hpp"
#include "chromaplan/views/run/recorded_run.hpp"
#include "chromaplan/views/workbench.hpp"
#include "source_dir.hpp"

namespace {

void usage() {
  std::fprintf(stderr,
               "usage: chromaplan-snapshot WORLD|LOG [--at TIME | --after-color C | --learning C | --end | --frame N]\n"
               "                           [--view all|field|camera|colorspace|editor|run|export] [--size WxH]\n"
               "                           [--seed N] [--illumination NAME] [--no-recovery] [--no-run]\n"
               "                           [--world WORLD] [--top-down] [--select ID] [--select-color C] [--export "
               "DIR] [--map-slice Y] --out FILE.png\n");
}

struct Args {
  std::string world, view = "all", out, frame = "0", afterColor, select, selectColor, at, learning, worldOpt,
                     illumination, exportDir;
  int w = 1280, h = 720;
  uint64_t seed = 1;
  int mapSlice = -1;
  bool topDown = false, noRun = false, recovery = true;
};

bool isLog(const std::string& p) {
  return p.size() > 6 && p.compare(p.size() - 6, 6, ".cplog") == 0;
}

bool parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&](std::string& dst) {
      if (i + 1 >= argc) return false;
      dst = argv[++i];
      return true;
    };
    if (s == "--view") {
      if (!value(a.view)) return false;
    } else if (s == "--out") {
      if (!value(a.out)) return false;
    } else if (s == "--frame") {
      if (!value(a.frame)) return false;
    } else if (s == "--after-color") {
      if (!value(a.afterColor)) return false;
    } else if (s == "--select") {
      if (!value(a.select)) return false;
    } else if (s == "--select-color") {
      if (!value(a.selectColor)) return false;
    } else if (s == "--at") {
      if (!value(a.at)) return false;
    } else if (s == "--map-slice") {
      std::string v;
      if (!value(v)) return false;
      a.mapSlice = std::atoi(v.c_str());
      if (a.mapSlice < 0 || a.mapSlice > 255) return false;
    } else if (s == "--export") {
      if (!value(a.exportDir)) return false;
    } else if (s == "--learning") {
      if (!value(a.learning)) return false;
    } else if (s == "--end") {
      a.frame = "end";
    } else if (s == "--world") {
      if (!value(a.worldOpt)) return false;
    } else if (s == "--illumination") {
      if (!value(a.illumination)) return false;
    } else if (s == "--seed") {
      std::string v;
      if (!value(v)) return false;
      char* e = nullptr;
      a.seed = std::strtoull(v.c_str(), &e, 10);
      if (!e || *e) return false;
    } else if (s == "--no-recovery") {
      a.recovery = false;
    } else if (s == "--no-run") {
      a.noRun = true;
    } else if (s == "--top-down") {
      a.topDown = true;
    } else if (s == "--size") {
      std::string v;
      if (!value(v) || std::sscanf(v.c_str(), "%dx%d", &a.w, &a.h) != 2 || a.w < 64 || a.h < 64 || a.w > 8192 ||
          a.h > 8192)
        return false;
    } else if (s == "-h" || s == "--help") {
      return false;
    } else if (!s.empty() && s[0] == '-') {
      std::fprintf(stderr, "chromaplan-snapshot: unknown option %s\n", s.c_str());
      return false;
    } else if (a.world.empty()) {
      a.world = s;
    } else {
      return false;
    }
  }
  return !a.world.empty() && !a.out.empty();
}

int resolveFrame(const cp::views::Workbench& wb, const Args& a) {
  const auto* t = wb.timeline();
  if (!t) return 0;
  if (!a.afterColor.empty()) return t->frameAfterColor(a.afterColor);
  if (!a.learning.empty()) return t->frameLearning(a.learning);
  if (!a.at.empty()) return t->frameAtTime(std::atof(a.at.c_str()));
  if (a.frame == "end") return t->frameCount() - 1;
  return std::atoi(a.frame.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, a)) {
    usage();
    return 2;
  }
  const auto layout = cp::views::layoutFromString(a.view);
  if (!layout) {
    std::fprintf(stderr, "chromaplan-snapshot: unknown view '%s'\n", a.view.c_str());
    return 2;
  }
  try {
    cp::views::ContextOptions co;
    co.width = a.w;
    co.height = a.h;
    auto ctx = cp::views::createOsmesaContext(co);
    cp::views::ImGuiSession session(*ctx, "", 1.0f);
    cp::views::WorkbenchOptions wo;
    wo.layout = *layout;
    wo.fixedLayout = true;
    wo.menuBar = *layout == cp::views::Layout::All;
    {
      cp::views::Workbench wb(wo);
      std::string err;
      const bool log = isLog(a.world);
      const std::string world =
          log ? cp::views::findWorldForLog(a.world, a.worldOpt, {".", cp::gui::sourceDir()}) : a.world;
      if (!wb.loadWorldFile(world, &err)) {
        std::fprintf(stderr, "chromaplan-snapshot: %s\n", err.c_str());
        return 1;
      }
      if (log) {
        wb.setTimeline(cp::views::recordReplay(wb.world(), a.world));
      } else if (!a.noRun) {
        cp::views::LiveRunRequest req;
        req.seed = a.seed;
        req.illumination = a.illumination;
        req.recovery = a.recovery;
        wb.runRequest() = req;
        wb.setTimeline(cp::views::recordLearningRun(wb.world(), req));
      }
      if (wb.timeline()) {
        wb.statusMessage = wb.timeline()->describe();
        if (const auto* rr = dynamic_cast<const cp::views::RecordedRun*>(wb.timeline()))
          std::printf("%s\nrecorded: %d frames, %zu images kept, %.1f MB\n", rr->describe().c_str(), rr->frameCount(),
                      rr->imageCount(), rr->memoryBytes() / 1e6);
      }
      const int frame = resolveFrame(wb, a);
      if (frame < 0) {
        std::fprintf(stderr, "chromaplan-snapshot: color '%s' was not %s in the run\n",
                     (a.afterColor.empty() ? a.learning : a.afterColor).c_str(),
                     a.afterColor.empty() ? "learnt from" : "finished");
        return 1;
      }
      wb.setFrame(frame);
      if (a.topDown) wb.field().setTopDown(true);
      if (a.mapSlice >= 0) {
        wb.showMapSlice = true;
        wb.mapSliceY = a.mapSlice;
      }
      if (!a.exportDir.empty()) {
        std::snprintf(wb.exportDirBuffer(), wb.exportDirBufferSize(), "%s", a.exportDir.c_str());
        std::string msg;
        if (!wb.exportColorMaps(a.exportDir, &msg)) {
          std::fprintf(stderr, "chromaplan-snapshot: %s\n", msg.c_str());
          return 1;
        }
      }
      if (!a.select.empty()) {
        const int i = wb.objectIndex(a.select);
        if (i < 0) {
          std::fprintf(stderr, "chromaplan-snapshot: no object '%s'\n", a.select.c_str());
          return 1;
        }
        wb.select(i);
      }
      if (!a.selectColor.empty()) {
        const int c = wb.colorIndex(a.selectColor);
        if (c < 0) {
          std::fprintf(stderr, "chromaplan-snapshot: no color '%s'\n", a.selectColor.c_str());
          return 1;
        }
        wb.selectColor(c);
      }
      // A few frames so auto-sized ImGui items settle; the last one is captured.
      for (int f = 0; f < 3; ++f) {
        session.beginFrame();
        wb.drawFrame();
        session.endFrame();
        ctx->swapBuffers();
      }
      cp::views::writePngAtomic(ctx->readPixels(), a.out);
    }
    std::printf("wrote %s (%dx%d, view %s, frame %s)\n", a.out.c_str(), a.w, a.h, a.view.c_str(),
                !a.afterColor.empty() ? ("after " + a.afterColor).c_str()
                : !a.learning.empty() ? ("learning " + a.learning).c_str()
                : !a.at.empty()       ? ("at " + a.at + " s").c_str()
                                      : a.frame.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chromaplan-snapshot: %s\n", e.what());
    return 1;
  }
}
