// chromaplan-snapshot: renders the GUI's panels/views headlessly (OSMesa, no X
// server) and writes a PNG atomically. Deterministic: fixed layout, no imgui.ini,
// fixed frame time, no wall-clock text, and a run is a pure function of (world, seed).
//
//   chromaplan-snapshot WORLD|LOG [--at TIME | --after-color C | --learning C | --end | --frame N | --modes]
//                       [--view all|field|camera|colorspace[-cbcr|-ycb|-ycr]|editor|run|export] [--size WxH]
//                       [--seed N] [--illumination NAME] [--no-recovery] [--no-run] [--unknown-start] [--no-modes]
//                       [--world WORLD] [--top-down] [--select ID] [--select-color C] [--export DIR] [--map-slice V]
//                       [--full-cube] [--shells 1,2,3] [--mouse X,Y] --out FILE.png
//
// WORLD: runs the learning (seed 1 unless --seed) synchronously and shows the chosen
// frame of the RecordedRun. --after-color C: the first frame after C's turn ended;
// --learning C: the first frame whose pixels were learnt for C (camera overlays). LOG (*.cplog): replays it through the
// planner (its world from the log metadata, or --world). Without a frame option: frame 0. --no-run renders the world
// alone (editor snapshots). --export DIR writes the color-map exports of the chosen frame into DIR first (as the Export
// panel's button does). colorspace-cbcr, -ycb, -ycr: the Color space panel's 2D projection, through --map-slice V
// (its third channel; 128 if not given). --full-cube and --shells are the 3D view's buttons and sigma toggles;
// --mouse puts the mouse at window pixel X,Y (the hover tooltips).
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/color/color_model.hpp"
#include "chromaplan/views/backend/render_context.hpp"
#include "chromaplan/views/imgui_session.hpp"
#include "chromaplan/views/run/recorded_run.hpp"
#include "chromaplan/views/vtk/colorspace_view.hpp"
#include "chromaplan/views/vtk/field3d_view.hpp"
#include "chromaplan/views/workbench.hpp"
#include "common/args.hpp"
#include "gui_common.hpp"

namespace {

const char kUsage[] =
    "usage: chromaplan-snapshot WORLD|LOG [--at TIME | --after-color C | --learning C | --end | --frame N | --modes]\n"
    "                           [--view all|field|camera|colorspace[-cbcr|-ycb|-ycr]|editor|run|export]\n"
    "                           [--size WxH]"
    "                           [--seed N] [--illumination NAME] [--no-recovery] [--no-run] [--unknown-start] "
    "[--no-modes]\n"
    "                           [--world WORLD] [--top-down] [--select ID] [--select-color C] [--export DIR]\n"
    "                           [--accepted-fill] [--map-slice V] [--correct X,Y,W,H=COLOR|remove] [--inspect X,Y]\n"
    "                           [--full-cube] [--shells 1,2,3] [--no-field-guides] [--no-event-ticks]\n"
    "                           [--mouse X,Y] --out FILE.png\n"
    "  --no-field-guides: Field 3D without its grid and legend; --no-event-ticks: no ticks under the timeline\n"
    "  --mouse X,Y: the mouse at window pixel X,Y (hover: tick tooltips, the field cursor's x/y, color space)\n"
    "  --unknown-start: the run as learn --unknown-start; --modes: the middle frame showing its bootstrap pose modes;\n"
    "  --no-modes: Field 3D without them\n";

struct Options {
  std::string world, view = "all", out, afterColor, select, selectColor, learning, worldOpt, illumination, exportDir,
                     atText, correctColor;
  std::optional<cv::Rect> correct;             // a map correction painted before the capture (and the export)
  std::optional<cv::Point> inspect;            // the pixel the inspector shows
  std::optional<cv::Point> mouse;              // window pixels
  std::optional<cp::views::Projection> plane;  // --view colorspace-KEY
  std::optional<std::array<bool, 3>> shells;   // 1, 2, 3 sigma
  bool fullCube = false;
  cp::views::Layout layout = cp::views::Layout::All;
  cp::cli::Size2 size{1280, 720};
  long frame = 0;
  bool end = false;
  std::optional<double> at;
  uint64_t seed = 1;
  int mapSlice = -1;
  bool topDown = false, noRun = false, recovery = true, help = false, acceptedFill = false;
  bool unknownStart = false, modes = false, noModes = false;
  bool noFieldGuides = false, noEventTicks = false;
};

// "1,2,3" -> {1, 2, 3}; {} if any part is not an integer.
std::vector<long> numbers(const std::string& text) {
  std::vector<long> out;
  size_t s = 0;
  while (s <= text.size()) {
    const size_t e = std::min(text.find(',', s), text.size());
    const auto v = cp::cli::parseLong(text.substr(s, e - s));
    if (!v) return {};
    out.push_back(*v);
    s = e + 1;
  }
  return out;
}

// Every option is checked here, before any rendering. Throws cp::cli::UsageError (exit 2).
Options parse(int argc, char** argv) {
  using cp::cli::UsageError;
  const cp::cli::Args args(
      std::vector<std::string>(argv + 1, argv + argc),
      {"view", "out", "frame", "after-color", "select", "select-color", "at", "map-slice", "export", "learning",
       "world", "illumination", "seed", "size", "correct", "inspect", "mouse", "shells"},
      {"end", "no-recovery", "no-run", "top-down", "full-cube", "accepted-fill", "no-field-guides", "no-event-ticks",
       "unknown-start", "modes", "no-modes"});
  Options o;
  o.help = args.wantsHelp();
  if (o.help) return o;
  const auto& pos = args.positional();
  if (pos.size() != 1)
    throw UsageError(pos.empty() ? "expected a WORLD or LOG"
                                 : "expected one WORLD or LOG, got '" + pos[0] + "' and '" + pos[1] + "'");
  o.world = pos[0];
  o.out = args.getOr("out", "");
  if (o.out.empty()) throw UsageError("option --out FILE.png is required");
  o.view = args.getOr("view", o.view);
  const std::string planePrefix = "colorspace-";
  if (o.view.rfind(planePrefix, 0) == 0) {
    o.plane = cp::views::projectionFromKey(o.view.substr(planePrefix.size()));
    if (!o.plane) throw UsageError("option --view: unknown view '" + o.view + "'");
  }
  const auto layout = cp::views::layoutFromString(o.plane ? "colorspace" : o.view);
  if (!layout) throw UsageError("option --view: unknown view '" + o.view + "'");
  o.layout = *layout;
  o.frame = args.getInt("frame", 0);
  if (o.frame < 0) throw UsageError("option --frame expects a frame number >= 0, got '" + *args.get("frame") + "'");
  o.end = args.has("end");
  o.unknownStart = args.has("unknown-start");
  o.modes = args.has("modes");
  o.noModes = args.has("no-modes");
  if (args.has("at")) {
    o.at = args.getDouble("at", 0);
    o.atText = *args.get("at");
  }
  o.afterColor = args.getOr("after-color", "");
  o.learning = args.getOr("learning", "");
  o.select = args.getOr("select", "");
  o.selectColor = args.getOr("select-color", "");
  o.exportDir = args.getOr("export", "");
  o.worldOpt = args.getOr("world", "");
  o.illumination = args.getOr("illumination", "");
  o.seed = args.getU64("seed", o.seed);
  o.size = args.getSize("size", o.size, 64, 8192);
  if (args.has("map-slice")) {
    const long v = args.getInt("map-slice", 0);
    if (v < 0 || v > 255)
      throw UsageError("option --map-slice expects a value 0..255, got '" + *args.get("map-slice") + "'");
    if (!o.plane) throw UsageError("option --map-slice needs a 2D color space view (--view colorspace-cbcr|ycb|ycr)");
    o.mapSlice = static_cast<int>(v);
  }
  if (auto c = args.get("correct")) {
    const size_t eq = c->find('=');
    const auto v = eq == std::string::npos ? std::vector<long>{} : numbers(c->substr(0, eq));
    if (v.size() != 4 || v[2] <= 0 || v[3] <= 0 || eq + 1 == c->size())
      throw UsageError("option --correct expects X,Y,W,H=COLOR or X,Y,W,H=remove, got '" + *c + "'");
    o.correct =
        cv::Rect(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]), static_cast<int>(v[3]));
    o.correctColor = c->substr(eq + 1);
  }
  if (auto c = args.get("inspect")) {
    const auto v = numbers(*c);
    if (v.size() != 2) throw UsageError("option --inspect expects X,Y, got '" + *c + "'");
    o.inspect = cv::Point(static_cast<int>(v[0]), static_cast<int>(v[1]));
  }
  if (auto c = args.get("mouse")) {
    const auto v = numbers(*c);
    if (v.size() != 2) throw UsageError("option --mouse expects X,Y, got '" + *c + "'");
    o.mouse = cv::Point(static_cast<int>(v[0]), static_cast<int>(v[1]));
  }
  if (auto c = args.get("shells")) {
    std::array<bool, 3> on{false, false, false};
    if (*c != "none") {
      const auto v = numbers(*c);
      if (v.empty() || std::any_of(v.begin(), v.end(), [](long k) { return k < 1 || k > 3; }))
        throw UsageError("option --shells expects sigmas from 1,2,3 (or none), got '" + *c + "'");
      for (long k : v) on[static_cast<size_t>(k - 1)] = true;
    }
    o.shells = on;
  }
  o.fullCube = args.has("full-cube");
  o.recovery = !args.has("no-recovery");
  o.noRun = args.has("no-run");
  o.topDown = args.has("top-down");
  o.acceptedFill = args.has("accepted-fill");
  o.noFieldGuides = args.has("no-field-guides");
  o.noEventTicks = args.has("no-event-ticks");
  return o;
}

int resolveFrame(const cp::views::Workbench& wb, const Options& a) {
  const auto* t = wb.timeline();
  if (!t) return 0;
  if (!a.afterColor.empty()) return t->frameAfterColor(a.afterColor);
  if (!a.learning.empty()) return t->frameLearning(a.learning);
  if (a.at) return t->frameAtTime(*a.at);
  if (a.end) return t->frameCount() - 1;
  if (a.modes) {
    const auto* rr = dynamic_cast<const cp::views::RecordedRun*>(t);
    return rr ? rr->frameShowingModes() : -1;
  }
  return static_cast<int>(std::min<long>(a.frame, t->frameCount() - 1));
}

std::string describeFrame(const Options& a) {
  if (!a.afterColor.empty()) return "after " + a.afterColor;
  if (!a.learning.empty()) return "learning " + a.learning;
  if (a.at) return "at " + a.atText + " s";
  if (a.modes) return "bootstrap modes";
  return a.end ? "end" : std::to_string(a.frame);
}

}  // namespace

int main(int argc, char** argv) {
  Options a;
  if (const auto rc = cp::cli::handleArguments("chromaplan-snapshot", kUsage, [&] {
        a = parse(argc, argv);
        return !a.help;
      }))
    return *rc;
  try {
    cp::views::ContextOptions co = cp::gui::contextOfSize(a.size);
    auto ctx = cp::views::createOsmesaContext(co);
    cp::views::ImGuiSession session(*ctx, "", 1.0f);
    cp::views::WorkbenchOptions wo;
    wo.layout = a.layout;
    wo.fixedLayout = true;
    wo.menuBar = a.layout == cp::views::Layout::All;
    {
      cp::views::Workbench wb(wo);
      std::string err;
      const bool log = cp::gui::isRunLog(a.world);
      const std::string world =
          log ? cp::views::findWorldForLog(a.world, a.worldOpt, {".", cp::gui::dataDir()}) : a.world;
      if (!wb.loadWorldFile(world, &err)) {
        std::fprintf(stderr, "chromaplan-snapshot: %s\n", err.c_str());
        return 1;
      }
      if (log) {
        wb.player().setTimeline(cp::views::recordReplay(wb.world(), a.world));
      } else if (!a.noRun) {
        cp::views::LiveRunRequest req;
        req.seed = a.seed;
        req.illumination = a.illumination;
        req.recovery = a.recovery;
        req.unknownStart = a.unknownStart;
        wb.player().request() = req;
        wb.player().setTimeline(cp::views::recordLearningRun(wb.world(), req));
      }
      if (wb.timeline()) {
        wb.statusMessage = wb.timeline()->describe();
        if (const auto* rr = dynamic_cast<const cp::views::RecordedRun*>(wb.timeline()))
          std::printf("%s\nrecorded: %d frames, %zu images kept, %.1f MB\n", rr->describe().c_str(), rr->frameCount(),
                      rr->imageCount(), rr->memoryBytes() / 1e6);
      }
      const int frame = resolveFrame(wb, a);
      if (frame < 0 && a.modes) {
        std::fprintf(stderr,
                     "chromaplan-snapshot: --modes: the run shows no bootstrap pose modes (a known start, "
                     "or a fix with one mode)\n");
        return 1;
      }
      if (frame < 0) {
        std::fprintf(stderr, "chromaplan-snapshot: color '%s' was not %s in the run\n",
                     (a.afterColor.empty() ? a.learning : a.afterColor).c_str(),
                     a.afterColor.empty() ? "learnt from" : "finished");
        return 1;
      }
      wb.player().setFrame(frame);
      if (a.topDown) wb.field().setTopDown(true);
      if (a.noFieldGuides) {
        wb.field().setGridVisible(false);
        wb.showFieldLegend = false;
      }
      if (a.noEventTicks) wb.showTimelineEvents = false;
      if (a.noModes) wb.showFieldModes = false;
      wb.cameraOverlay().acceptedFill = a.acceptedFill;  // the Camera panel's "fill" box
      if (a.plane) {
        wb.colorSpacePlane = a.plane;
        if (a.mapSlice >= 0) wb.planeSlice[static_cast<size_t>(*a.plane)] = a.mapSlice;
      }
      if (a.shells)
        for (int k = 1; k <= 3; ++k) wb.colorSpace().setShell(k, (*a.shells)[static_cast<size_t>(k - 1)]);
      if (a.fullCube) wb.colorSpace().setFullCube(true);
      if (a.correct) {
        // Draw one frame first so the camera state of the chosen frame is in place.
        session.beginFrame();
        wb.drawFrame();
        session.endFrame();
        const auto set = wb.currentModels();
        const int label = a.correctColor == "remove" ? 0 : (set ? set->find(a.correctColor) : 0);
        if (!set || (label == 0 && a.correctColor != "remove") || !wb.correctPixels(*a.correct, label)) {
          std::fprintf(stderr, "chromaplan-snapshot: --correct: no color '%s' or no pixel in the box\n",
                       a.correctColor.c_str());
          return 1;
        }
        wb.pixelSelection = a.correct;
      }
      if (a.inspect) wb.inspectedPixel = a.inspect;
      // The snapshot exports the chosen frame's models, and shows a relative directory so
      // that the pixels do not depend on where the tree is checked out.
      wb.setExportCurrentFrame(true);
      std::snprintf(wb.exportDirBuffer(), wb.exportDirBufferSize(), "%s",
                    a.exportDir.empty() ? "export" : a.exportDir.c_str());
      if (!a.exportDir.empty()) {
        std::string msg;
        if (!wb.exportColorMaps(a.exportDir, &msg)) {
          std::fprintf(stderr, "chromaplan-snapshot: %s\n", msg.c_str());
          return 1;
        }
      }
      if (!a.select.empty()) {
        const int i = wb.document().objectIndex(a.select);
        if (i < 0) {
          std::fprintf(stderr, "chromaplan-snapshot: no object '%s'\n", a.select.c_str());
          return 1;
        }
        wb.document().select(i);
      }
      if (!a.selectColor.empty()) {
        const int c = wb.document().colorIndex(a.selectColor);
        if (c < 0) {
          std::fprintf(stderr, "chromaplan-snapshot: no color '%s'\n", a.selectColor.c_str());
          return 1;
        }
        wb.document().selectColor(c);
      }
      // A few frames so auto-sized ImGui items settle; the last one is captured.
      for (int f = 0; f < 3; ++f) {
        // The OSMesa context has no pointer: the position set here is what ImGui sees.
        if (a.mouse) ImGui::GetIO().MousePos = ImVec2(static_cast<float>(a.mouse->x), static_cast<float>(a.mouse->y));
        session.beginFrame();
        wb.drawFrame();
        session.endFrame(true);  // every frame drawn: the last one is read back
        ctx->swapBuffers();
      }
      cp::views::writePngAtomic(ctx->readPixels(), a.out);
    }
    std::printf("wrote %s (%dx%d, view %s, frame %s)\n", a.out.c_str(), a.size.w, a.size.h, a.view.c_str(),
                describeFrame(a).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "chromaplan-snapshot: %s\n", e.what());
    return 1;
  }
}
