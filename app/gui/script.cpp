#include "script.hpp"

#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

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
      } else if (c == "expect-run" && (need(1) || need(2))) {
        const auto* t = wb.timeline();
        if (!t || t->frameCount() <= 0) return fail("no run loaded");
        if (need(2) && t->frameAfterColor(w[1]) < 0) return fail("color '" + w[1] + "' never finished in the run");
      } else if (c == "frame" && need(2)) {
        wb.player().setFrame(w[1] == "end" && wb.timeline() ? wb.timeline()->frameCount() - 1
                                                            : static_cast<int>(integer(w[1])));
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
