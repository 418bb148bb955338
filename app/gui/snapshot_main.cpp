// chromaplan-snapshot: renders the GUI's panels/views headlessly (OSMesa, no X
// server) and writes a PNG atomically. Deterministic: fixed layout, no imgui.ini,
// fixed frame time, no wall-clock text.
//
//   chromaplan-snapshot WORLD [--view all|field|camera|colorspace|editor]
//                       [--size WxH] [--frame N|end] [--top-down] [--select ID] --out FILE.png
//
// Run-state source: today the frame indexes the scaffold RunTimeline. When run
// logs exist, add --run LOG plus --at/--after-color/--end: build a RunTimeline
// from the log, call Workbench::setTimeline(), and map the option to a frame
// (RunTimeline::frameAfterColor covers --after-color). See resolveFrame().
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "backend/render_context.hpp"
#include "imgui_session.hpp"
#include "workbench.hpp"

namespace {

void usage() {
  std::fprintf(stderr,
               "usage: chromaplan-snapshot WORLD [--view all|field|camera|colorspace|editor] [--size WxH]\n"
               "                           [--frame N|end] [--after-color NAME] [--top-down] [--select ID]\n"
               "                           --out FILE.png\n");
}

struct Args {
  std::string world, view = "all", out, frame = "0", afterColor, select;
  int w = 1280, h = 720;
  bool topDown = false;
};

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
      if (!wb.loadWorldFile(a.world, &err)) {
        std::fprintf(stderr, "chromaplan-snapshot: %s\n", err.c_str());
        return 1;
      }
      const int frame = resolveFrame(wb, a);
      if (frame < 0) {
        std::fprintf(stderr, "chromaplan-snapshot: color '%s' is not in the run\n", a.afterColor.c_str());
        return 1;
      }
      wb.setFrame(frame);
      if (a.topDown) wb.field().setTopDown(true);
      if (!a.select.empty()) {
        const int i = wb.objectIndex(a.select);
        if (i < 0) {
          std::fprintf(stderr, "chromaplan-snapshot: no object '%s'\n", a.select.c_str());
          return 1;
        }
        wb.select(i);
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
                a.afterColor.empty() ? a.frame.c_str() : a.afterColor.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chromaplan-snapshot: %s\n", e.what());
    return 1;
  }
}
