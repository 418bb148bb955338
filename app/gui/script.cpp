#include "script.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/views/asset_paths.hpp"
#include "chromaplan/views/backend/render_context.hpp"
#include "chromaplan/views/imgui_session.hpp"
#include "chromaplan/views/redraw.hpp"
#include "chromaplan/views/run/pixel_inspector.hpp"
#include "chromaplan/views/vtk/colorspace_view.hpp"
#include "chromaplan/views/vtk/field3d_view.hpp"
#include "chromaplan/views/workbench.hpp"
#include "common/args.hpp"

namespace cp::gui {

namespace {
// A malformed number ends the script: a typo must not silently mean 0.
struct BadNumber {
  std::string text;
};
template <class T>
T valueOf(const std::optional<T>& v, const std::string& text) {
  if (!v) throw BadNumber{text};
  return *v;
}
long integer(const std::string& t) {
  return valueOf(cli::parseLong(t), t);
}
double number(const std::string& t) {
  return valueOf(cli::parseDouble(t), t);
}
uint64_t seed(const std::string& t) {
  return valueOf(cli::parseU64(t), t);
}
double nowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
bool popupOpen() {
  return ImGui::GetCurrentContext()->OpenPopupStack.Size > 0;
}
long vtkRenders(views::Workbench& wb) {
  return wb.field().renderCount() + wb.colorSpace().renderCount();
}

// "ctrl+shift+z" -> GLFW key codes, modifiers first; empty if a name is unknown.
std::vector<int> keyChord(const std::string& spec) {
  static const std::pair<const char*, int> kNamed[] = {
      {"ctrl", GLFW_KEY_LEFT_CONTROL}, {"shift", GLFW_KEY_LEFT_SHIFT}, {"alt", GLFW_KEY_LEFT_ALT},
      {"space", GLFW_KEY_SPACE},       {"left", GLFW_KEY_LEFT},        {"right", GLFW_KEY_RIGHT},
      {"home", GLFW_KEY_HOME},         {"end", GLFW_KEY_END},          {"escape", GLFW_KEY_ESCAPE},
      {"enter", GLFW_KEY_ENTER},       {"tab", GLFW_KEY_TAB}};
  std::vector<int> keys;
  std::istringstream ss(spec);
  for (std::string part; std::getline(ss, part, '+');) {
    int code = -1;
    for (const auto& [name, k] : kNamed)
      if (part == name) code = k;
    if (part.size() == 1 && (std::isalnum(static_cast<unsigned char>(part[0])) || part == "[" || part == "]"))
      code = std::toupper(static_cast<unsigned char>(part[0]));  // GLFW letters, digits and brackets are ASCII
    if (code < 0) return {};
    keys.push_back(code);
  }
  return keys;
}

// The words from `first` on, joined by single spaces (titles and messages).
std::string rest(const std::vector<std::string>& w, size_t first) {
  std::string out;
  for (size_t i = first; i < w.size(); ++i) out += (i > first ? " " : "") + w[i];
  return out;
}
}  // namespace

Script::Script(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read script " + path);
  std::string text;
  int n = 0;
  while (std::getline(in, text)) {
    ++n;
    std::istringstream ss(text);
    Line l{n, {}};
    for (std::string w; ss >> w;) l.words.push_back(w);
    if (l.words.empty() || l.words[0][0] == '#') continue;
    lines_.push_back(std::move(l));
  }
}

bool Script::step(views::Workbench& wb, std::string& shot) {
  if (failed_ || quit_) return false;
  if (waitRun_) {
    if (wb.player().job().running() || wb.player().job().finished()) return true;  // drawFrame() takes the finished run
    waitRun_ = false;
    if (!wb.timeline() || wb.timeline()->frameCount() <= 0) {
      failed_ = true;
      error_ = path_ + ": learning run produced no run: " + wb.statusMessage;
      return false;
    }
  }
  if (wait_ > 0) {
    --wait_;
    return true;
  }
  if (waitFor_ != WaitFor::None) {
    const bool met = waitFor_ == WaitFor::Modal   ? wb.shownModal() == waitTitle_
                     : waitFor_ == WaitFor::Popup ? popupOpen()
                                                  : false;
    if (!met && nowSeconds() < waitUntil_) return true;
    if (!met && waitFor_ != WaitFor::Time) {
      failed_ = true;
      error_ = path_ + ": timed out waiting for " +
               (waitFor_ == WaitFor::Modal ? "the modal '" + waitTitle_ + "' (shown: '" + wb.shownModal() + "')"
                                           : std::string("a menu or popup to open"));
      return false;
    }
    waitFor_ = WaitFor::None;
  }
  for (auto k = held_.rbegin(); k != held_.rend(); ++k) ctx_->injectKey(*k, false);
  held_.clear();
  while (pc_ < lines_.size()) {
    const Line& l = lines_[pc_++];
    const auto& w = l.words;
    auto fail = [&](const std::string& msg) {
      failed_ = true;
      error_ = path_ + ":" + std::to_string(l.number) + ": " + msg;
      return false;
    };
    auto need = [&](size_t n) { return w.size() == n; };
    views::WorldDocument& doc = wb.document();
    try {
      const std::string& c = w[0];
      if (c == "load" && need(2)) {
        std::string err;
        if (!wb.loadWorldFile(w[1], &err)) return fail("load failed: " + err);
      } else if (c == "move" && need(4)) {
        if (!doc.moveObject(w[1], number(w[2]), number(w[3]))) return fail("no object '" + w[1] + "'");
        return true;  // let a frame show the result
      } else if (c == "expect-violation" && (need(1) || need(2))) {
        if (doc.violations().empty()) return fail("expected a constraint violation, there is none");
        if (need(2)) {
          const int i = doc.objectIndex(w[1]);
          bool found = false;
          for (const auto& v : doc.violations()) found |= v.objectA == i || v.objectB == i;
          if (!found) return fail("no violation involves '" + w[1] + "'");
        }
      } else if (c == "expect-no-violation" && need(1)) {
        if (!doc.violations().empty()) return fail("unexpected violation: " + doc.violations()[0].message);
      } else if (c == "save" && need(2)) {
        std::string err;
        if (!wb.saveWorldFile(w[1], &err)) return fail("save failed: " + err);
      } else if (c == "screenshot" && need(2)) {
        shot = w[1];
        return true;
      } else if (c == "expect-window-shown" && need(1)) {
        // What the window shows now (the frames so far as presented) against the back buffer
        // they were drawn into, color only (the window has no alpha).
        if (!ctx_) return fail("expect-window-shown needs the window");
        const views::RgbaImage shown = ctx_->readWindow(), drawn = ctx_->readPixels();
        if (shown.width != drawn.width || shown.height != drawn.height) return fail("the window has another size");
        long differ = 0;
        for (size_t i = 0; i < shown.pixels.size(); i += 4)
          differ += !std::equal(&shown.pixels[i], &shown.pixels[i] + 3, &drawn.pixels[i]);
        if (differ) return fail("the window shows " + std::to_string(differ) + " pixels other than the frame drawn");
      } else if (c == "frames" && need(2)) {
        wait_ = std::max(0L, integer(w[1]) - 1);
        return true;
      } else if (c == "play" && need(1)) {
        wb.player().setPlaying(true);
      } else if (c == "pause" && need(1)) {
        wb.player().setPlaying(false);
      } else if (c == "undo" && need(1)) {
        if (!doc.undo()) return fail("nothing to undo");
      } else if (c == "redo" && need(1)) {
        if (!doc.redo()) return fail("nothing to redo");
      } else if (c == "top-down" && need(2)) {
        wb.field().setTopDown(w[1] == "on");
      } else if (c == "run-learning" && (need(1) || need(2))) {
        views::LiveRunRequest r = wb.player().request();
        if (need(2)) r.seed = seed(w[1]);
        if (!wb.startLearningRun(r)) return fail("a run is already in progress");
        waitRun_ = true;
        return true;
      } else if (c == "replay" && need(2)) {
        if (!wb.startReplay(w[1])) return fail("a run is already in progress");
        waitRun_ = true;
        return true;
      } else if (c == "wait-run" && need(1)) {
        if (!wb.player().job().running() && !wb.player().job().finished() && !wb.timeline())
          return fail("no run in progress or loaded");
        waitRun_ = true;  // a run started by a menu or dialog (File > Open run log...)
        return true;
      } else if (c == "expect-run" && (need(1) || need(2))) {
        const auto* t = wb.timeline();
        if (!t || t->frameCount() <= 0) return fail("no run loaded");
        if (need(2) && t->frameAfterColor(w[1]) < 0) return fail("color '" + w[1] + "' never finished in the run");
      } else if (c == "expect-no-run" && need(1)) {
        if (wb.timeline() || wb.player().job().running()) return fail("a run is loaded or running");
      } else if (c == "frame" && need(2)) {
        wb.player().setFrame(w[1] == "end" && wb.timeline() ? wb.timeline()->frameCount() - 1
                                                            : static_cast<int>(integer(w[1])));
      } else if (c == "expect-frame" && need(2)) {
        const auto* t = wb.timeline();
        if (!t) return fail("no run loaded");
        const long want = w[1] == "end" ? t->frameCount() - 1 : integer(w[1]);
        if (wb.frame() != want) return fail("the frame is " + std::to_string(wb.frame()) + ", expected " + w[1]);
      } else if (c == "speed" && need(2)) {
        wb.player().setSpeed(number(w[1]));
      } else if (c == "expect-speed" && need(2)) {
        if (std::fabs(wb.player().speed() - number(w[1])) > 1e-9)
          return fail("playback speed is " + std::to_string(wb.player().speed()) + ", expected " + w[1]);
      } else if (c == "expect-field-ground" && need(3)) {
        // The Field 3D cursor readout's inverse: field point -> pixel of the last render -> field point.
        const Eigen::Vector2d want(number(w[1]), number(w[2]));
        const Eigen::Vector2d px = wb.field().worldToImage(Eigen::Vector3d(want.x(), want.y(), 0));
        const auto got = wb.field().groundAt(ImVec2(static_cast<float>(px.x()), static_cast<float>(px.y())));
        if (!got) return fail("pixel " + std::to_string(px.x()) + "," + std::to_string(px.y()) + " shows no ground");
        if ((*got - want).norm() > 0.01)
          return fail("the ground under " + w[1] + "," + w[2] + " reads " + std::to_string(got->x()) + "," +
                      std::to_string(got->y()));
      } else if (c == "next-phase" && need(1)) {
        const int before = wb.frame();
        wb.player().stepPhase();
        if (wb.frame() <= before) return fail("next-phase did not advance");
      } else if (c == "next-color" && need(1)) {
        const int before = wb.frame();
        wb.player().stepColor();
        if (wb.frame() <= before) return fail("next-color did not advance");
      } else if (c == "export" && need(2)) {
        std::string msg;
        if (!wb.exportColorMaps(w[1], &msg)) return fail(msg);
      } else if (c == "open" && need(2)) {
        wb.requestOpen(w[1]);  // File > Open world...: prompts if dirty, an error in a modal
        return true;
      } else if (c == "expect-world" && w.size() >= 2) {
        if (doc.world().name != rest(w, 1))
          return fail("the world is '" + doc.world().name + "', expected '" + rest(w, 1) + "'");
      } else if (c == "key" && need(2)) {
        if (!ctx_) return fail("no window to send keys to");
        held_ = keyChord(w[1]);
        if (held_.empty()) return fail("unknown key '" + w[1] + "'");
        for (const int k : held_) ctx_->injectKey(k, true);
        return true;  // one frame sees the keys down
      } else if (c == "click" && need(3)) {
        if (!ctx_) return fail("no window to click in");
        ctx_->injectClick(number(w[1]), number(w[2]));
        return true;  // the button is down for one frame
      } else if ((c == "signal" && w.size() >= 3) || (c == "signal-menu" && w.size() >= 3)) {
        // For a driver outside the app (tests/snapshot/xdotool_driver.sh): "N ACTION..." in FILE.
        std::string what = rest(w, 2);
        if (c == "signal-menu") {
          const auto r = wb.menuItemRect(what);
          if (!r) return fail("the menu item '" + what + "' was not drawn in the last frame");
          what = "click " + std::to_string(static_cast<int>(r->x + r->w / 2)) + " " +
                 std::to_string(static_cast<int>(r->y + r->h / 2));
        }
        writeFileAtomic(w[1], std::to_string(++signals_) + " " + what + "\n");
        return true;
      } else if (c == "wait-modal" && w.size() >= 3) {
        waitFor_ = WaitFor::Modal;
        waitTitle_ = rest(w, 2);
        waitUntil_ = nowSeconds() + number(w[1]);
        return true;
      } else if ((c == "wait-popup" || c == "wait-seconds") && need(2)) {
        waitFor_ = c == "wait-popup" ? WaitFor::Popup : WaitFor::Time;
        waitUntil_ = nowSeconds() + number(w[1]);
        return true;
      } else if (c == "expect-popup" && need(2)) {
        // Any menu, popup or modal open (ImGui's popup stack, kept between frames).
        const bool open = popupOpen();
        if (open != (w[1] == "on"))
          return fail(std::string("expect-popup ") + w[1] + ": it is " + (open ? "on" : "off"));
      } else if (c == "press" && w.size() >= 2) {
        if (wb.shownModal().empty()) return fail("no modal open to press '" + rest(w, 1) + "' in");
        wb.pressModalButton(rest(w, 1));
        return true;
      } else if (c == "expect-modal" && w.size() >= 2) {
        if (wb.shownModal() != rest(w, 1))
          return fail("expected the modal '" + rest(w, 1) + "', shown: '" + wb.shownModal() + "'");
      } else if (c == "expect-no-modal" && need(1)) {
        if (!wb.shownModal().empty()) return fail("unexpected modal '" + wb.shownModal() + "'");
      } else if (c == "expect-status" && w.size() >= 2) {
        if (wb.statusMessage.find(rest(w, 1)) == std::string::npos)
          return fail("status is '" + wb.statusMessage + "', expected it to contain '" + rest(w, 1) + "'");
      } else if ((c == "expect-playing" || c == "expect-dirty" || c == "expect-stale") && need(2)) {
        if (w[1] != "on" && w[1] != "off") return fail(c + " takes on or off");
        const bool is = c == "expect-playing" ? wb.player().playing()
                        : c == "expect-dirty" ? doc.dirty()
                                              : wb.runStale();
        if (is != (w[1] == "on")) return fail(c + " " + w[1] + ": it is " + (is ? "on" : "off"));
      } else if (c == "expect-window-within" && need(3)) {
        if (!ctx_) return fail("no window");
        const int fw = ctx_->framebufferWidth(), fh = ctx_->framebufferHeight();
        if (fw > integer(w[1]) || fh > integer(w[2]))
          return fail("window is " + std::to_string(fw) + "x" + std::to_string(fh) + ", larger than " + w[1] + "x" +
                      w[2]);
      } else if (c == "ui-scale" && need(2)) {
        wb.requestUiScale(static_cast<float>(number(w[1])));  // as View > UI scale
        return true;
      } else if (c == "expect-ui-scale" && need(2)) {
        if (!session_) return fail("no ImGui session");
        if (std::fabs(session_->uiScale() - number(w[1])) > 1e-3)
          return fail("UI scale is " + std::to_string(session_->uiScale()) + ", expected " + w[1]);
      } else if (c == "open-image" && need(2)) {
        std::string err;
        if (!wb.openImage(w[1], &err)) return fail("open-image failed: " + err);
        return true;
      } else if (c == "select" && need(5)) {
        wb.pixelSelection = cv::Rect(static_cast<int>(integer(w[1])), static_cast<int>(integer(w[2])),
                                     static_cast<int>(integer(w[3])), static_cast<int>(integer(w[4])));
      } else if (c == "correct" && need(2)) {
        const auto set = wb.currentModels();
        if (!set) return fail("no models to correct");
        if (!wb.pixelSelection) return fail("nothing selected");
        const int label = w[1] == "remove" ? 0 : set->find(w[1]);
        if (w[1] != "remove" && label == 0) return fail("no color '" + w[1] + "' in the models");
        if (!wb.correctPixels(*wb.pixelSelection, label)) return fail("the selection holds no pixel");
        return true;  // let a frame show the result
      } else if ((c == "expect-label" || c == "expect-label-not") && need(4)) {
        const auto set = wb.currentModels();
        const color::ColorMap* map = wb.shownMap();
        views::PixelInfo info;
        if (!set || !map ||
            !views::inspectPixel(wb.runState().camera.ycbcr, static_cast<int>(integer(w[1])),
                                 static_cast<int>(integer(w[2])), *map, *set, info))
          return fail("no pixel " + w[1] + "," + w[2] + " with a map to look it up in");
        const std::string is = info.label ? set->at(info.label).name : "none";
        if ((is == w[3]) != (c == "expect-label"))
          return fail("pixel " + w[1] + "," + w[2] + " (Y " + std::to_string(info.y) + " Cb " +
                      std::to_string(info.cb) + " Cr " + std::to_string(info.cr) + ") is '" + is + "'");
      } else if (c == "expect-corrections" && need(2)) {
        if (static_cast<long>(wb.correctionCount()) != integer(w[1]))
          return fail("there are " + std::to_string(wb.correctionCount()) + " corrections, expected " + w[1]);
      } else if (c == "expect-ui-font" && need(2)) {
        if (!session_) return fail("no ImGui session");
        const std::string f = session_->fontFile();
        const std::string got = f.empty() ? "bitmap" : std::filesystem::path(f).filename().string();
        if (got != w[1]) return fail("UI font is " + (f.empty() ? got : f) + ", expected " + w[1]);
      } else if (c == "expect-window-icon" && need(1)) {
        if (!ctx_ || ctx_->windowIconCount() == 0) return fail("the window has no icon");
      } else if (c == "expect-data-dir" && need(2)) {
        std::error_code ec;
        if (!std::filesystem::equivalent(views::dataDir(), w[1], ec))
          return fail("data directory is " + views::dataDir() + ", expected " + w[1]);
      } else if (c == "colorspace-view" && need(2)) {
        if (w[1] == "3d") {
          wb.colorSpacePlane.reset();
        } else {
          wb.colorSpacePlane = views::projectionFromKey(w[1]);
          if (!wb.colorSpacePlane) return fail("no color space view '" + w[1] + "' (3d, cbcr, ycb, ycr)");
        }
      } else if (c == "colorspace-full-cube" && need(2)) {
        wb.colorSpace().setFullCube(w[1] == "on");
      } else if (c == "colorspace-sigma" && need(3)) {
        const long k = integer(w[1]);
        if (k < 1 || k > 3) return fail("colorspace-sigma expects 1, 2 or 3");
        wb.colorSpace().setShell(static_cast<int>(k), w[2] == "on");
      } else if (c == "expect-colorspace-box" && need(2)) {
        const bool full = wb.colorSpace().shownBox() == color::ChannelBox{};
        if ((w[1] == "full") != full)
          return fail(std::string("the color space shows ") + (full ? "the full cube" : "a fitted box"));
      } else if (c == "mark-renders" && need(1)) {
        rendersAtMark_ = vtkRenders(wb);
      } else if (c == "expect-renders" && need(2)) {
        const long n = vtkRenders(wb) - rendersAtMark_;
        const bool ok = w[1] == "none" ? n == 0 : w[1] == "some" ? n > 0 : n == integer(w[1]);
        if (!ok) return fail("VTK views rendered " + std::to_string(n) + " times since mark-renders, expected " + w[1]);
      } else if (c == "render-every-frame" && need(2)) {
        views::setDrawEveryFrame(w[1] == "on");
      } else if (c == "skip-present" && need(1)) {
        skipPresent_ = true;  // expect-window-shown's negative twin
      } else if (c == "menu" && w.size() >= 2) {
        // A menu item by its path ("File/Open run log"): the same action as clicking it.
        std::string err;
        if (!wb.runMenuAction(rest(w, 1), &err)) return fail(err);
        return true;
      } else if (c == "dialog-name" && w.size() >= 2) {
        if (wb.fileDialog().title() != wb.shownModal()) return fail("no file dialog open");
        wb.fileDialog().typeName(rest(w, 1));  // as typed into the name field
      } else if (c == "dialog-dir" && need(2)) {
        if (wb.fileDialog().title() != wb.shownModal()) return fail("no file dialog open");
        wb.fileDialog().goTo(w[1]);
        return true;
      } else if (c == "dialog-filter" && need(2)) {
        if (!wb.fileDialog().chooseFilter(static_cast<size_t>(integer(w[1])))) return fail("no filter " + w[1]);
      } else if (c == "expect-dialog-entry" && need(3)) {
        bool found = false;
        for (const auto& e : wb.fileDialog().listing().entries) found |= e.name == w[1];
        if (found != (w[2] == "on"))
          return fail("the file dialog " + std::string(found ? "lists" : "does not list") + " '" + w[1] + "' in " +
                      wb.fileDialog().listing().dir);
      } else if (c == "expect-dialog-error" && w.size() >= 2) {
        if (wb.fileDialog().error().find(rest(w, 1)) == std::string::npos)
          return fail("the file dialog's error is '" + wb.fileDialog().error() + "'");
      } else if (c == "expect-recent" && need(2)) {
        if (static_cast<long>(wb.recentFiles().size()) != integer(w[1]))
          return fail("there are " + std::to_string(wb.recentFiles().size()) + " recent files, expected " + w[1]);
      } else if (c == "open-recent" && need(2)) {
        wb.openRecent(static_cast<size_t>(integer(w[1]) - 1));  // File > Recent files > N
        return true;
      } else if (c == "expect-colors" && need(2)) {
        std::string names;
        for (const auto& col : doc.world().colors) names += (names.empty() ? "" : ",") + col.name;
        if (names != w[1]) return fail("the colors are '" + names + "', expected '" + w[1] + "'");
      } else if (c == "expect-table-colors" && need(2)) {
        // The Colors table's rows (Workbench::colorRows, what the panel draws).
        std::string names;
        for (const auto& r : wb.colorRows()) names += (names.empty() ? "" : ",") + r.name;
        if (names != w[1]) return fail("the Colors table lists '" + names + "', expected '" + w[1] + "'");
      } else if (c == "expect-table-count" && need(3)) {
        // A row's N column (pixels in the color's Gaussian); `-` for a color with no Gaussian.
        std::string got = "no row";
        for (const auto& r : wb.colorRows())
          if (r.name == w[1]) got = r.gaussian ? std::to_string(r.gaussian->samples) : "-";
        if (got != w[2]) return fail("the Colors table's N of " + w[1] + " is " + got + ", expected " + w[2]);
      } else if (c == "expect-objects" && need(2)) {
        if (static_cast<long>(doc.world().objects.size()) != integer(w[1]))
          return fail("the world has " + std::to_string(doc.world().objects.size()) + " objects, expected " + w[1]);
      } else if (c == "expect-panel" && w.size() >= 3) {
        const std::string title = rest(w, 2), state = w[1];
        bool found = false;
        for (const views::PanelSpec& s : views::panelTable())
          if (title == s.title) {
            found = true;
            if (wb.visible(s.panel) != (state == "on")) return fail("panel '" + title + "' is not " + state);
          }
        if (!found) return fail("no panel '" + title + "'");
      } else if (c == "expect-panel-at" && w.size() >= 4) {
        // expect-panel-at X Y TITLE: the panel's window covers window point X,Y (tiling).
        const std::string title = rest(w, 3);
        const ImGuiWindow* win = ImGui::FindWindowByName(title.c_str());
        const float x = static_cast<float>(number(w[1])), y = static_cast<float>(number(w[2]));
        if (!win || x < win->Pos.x || y < win->Pos.y || x >= win->Pos.x + win->Size.x || y >= win->Pos.y + win->Size.y)
          return fail("panel '" + title + "' is not at " + w[1] + "," + w[2]);
      } else if (c == "expect-tiled" && need(2)) {
        if (wb.tiled() != (w[1] == "on")) return fail(std::string("tiling is ") + (wb.tiled() ? "on" : "off"));
      } else if (c == "move-panel" && w.size() >= 4) {
        // move-panel X Y TITLE: as if the user dragged the window there.
        ImGui::SetWindowPos(rest(w, 3).c_str(),
                            ImVec2(static_cast<float>(number(w[1])), static_cast<float>(number(w[2]))));
        return true;
      } else if (c == "export-here" && need(2)) {
        // The Export panel's buttons into its directory field: the "Overwrite?" prompt
        // comes up if files are there; the status line says what was written.
        using E = views::Workbench::Export;
        if (w[1] != "colormaps" && w[1] != "stats" && w[1] != "camera")
          return fail("export-here colormaps|stats|camera");
        wb.requestExport(w[1] == "colormaps" ? E::ColorMaps : w[1] == "stats" ? E::StatsJson : E::Camera);
        return true;
      } else if (c == "expect-export-dir" && need(2)) {
        if (std::string(wb.exportDirBuffer()) != w[1])
          return fail("the export directory is '" + std::string(wb.exportDirBuffer()) + "'");
      } else if (c == "export-current-frame" && need(2)) {
        wb.setExportCurrentFrame(w[1] == "on");
      } else if (c == "expect-export-current-frame" && need(2)) {
        if (wb.exportCurrentFrame() != (w[1] == "on"))
          return fail(std::string("\"current frame\" is ") + (wb.exportCurrentFrame() ? "on" : "off"));
      } else if (c == "expect-png" && need(4)) {
        const cv::Mat img = cv::imread(w[1], cv::IMREAD_UNCHANGED);
        if (img.empty()) return fail("no PNG " + w[1]);
        if (img.cols != integer(w[2]) || img.rows != integer(w[3]))
          return fail(w[1] + " is " + std::to_string(img.cols) + "x" + std::to_string(img.rows));
      } else if (c == "fail" && w.size() >= 2) {
        return fail(rest(w, 1));
      } else if (c == "quit" && need(1)) {
        quit_ = true;
        return false;
      } else {
        return fail("bad command '" + c + "' (or wrong number of arguments)");
      }
    } catch (const BadNumber& b) {
      return fail("'" + b.text + "' is not a number");
    }
  }
  return false;
}

}  // namespace cp::gui
