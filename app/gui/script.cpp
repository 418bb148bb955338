#include "script.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "chromaplan/views/workbench.hpp"

namespace cp::gui {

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
    if (wb.job().running() || wb.job().finished()) return true;  // drawFrame() takes the finished run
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
    const std::string& c = w[0];
    if (c == "load" && need(2)) {
      std::string err;
      if (!wb.loadWorldFile(w[1], &err)) return fail("load failed: " + err);
    } else if (c == "move" && need(4)) {
      if (!wb.moveObject(w[1], std::atof(w[2].c_str()), std::atof(w[3].c_str())))
        return fail("no object '" + w[1] + "'");
      return true;  // let a frame show the result
    } else if (c == "expect-violation" && (need(1) || need(2))) {
      if (wb.violations().empty()) return fail("expected a constraint violation, there is none");
      if (need(2)) {
        const int i = wb.objectIndex(w[1]);
        bool found = false;
        for (const auto& v : wb.violations()) found |= v.objectA == i || v.objectB == i;
        if (!found) return fail("no violation involves '" + w[1] + "'");
      }
    } else if (c == "expect-no-violation" && need(1)) {
      if (!wb.violations().empty()) return fail("unexpected violation: " + wb.violations()[0].message);
    } else if (c == "save" && need(2)) {
      std::string err;
      if (!wb.saveWorldFile(w[1], &err)) return fail("save failed: " + err);
    } else if (c == "screenshot" && need(2)) {
      shot = w[1];
      return true;
    } else if (c == "frames" && need(2)) {
      wait_ = std::max(0, std::atoi(w[1].c_str()) - 1);
      return true;
    } else if (c == "play" && need(1)) {
      wb.setPlaying(true);
    } else if (c == "pause" && need(1)) {
      wb.setPlaying(false);
    } else if (c == "undo" && need(1)) {
      if (!wb.undo()) return fail("nothing to undo");
    } else if (c == "redo" && need(1)) {
      if (!wb.redo()) return fail("nothing to redo");
    } else if (c == "top-down" && need(2)) {
      wb.field().setTopDown(w[1] == "on");
    } else if (c == "run-learning" && (need(1) || need(2))) {
      views::LiveRunRequest r = wb.runRequest();
      if (need(2)) r.seed = std::strtoull(w[1].c_str(), nullptr, 10);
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
      wb.setFrame(w[1] == "end" && wb.timeline() ? wb.timeline()->frameCount() - 1 : std::atoi(w[1].c_str()));
    } else if (c == "next-phase" && need(1)) {
      const int before = wb.frame();
      wb.stepPhase();
      if (wb.frame() <= before) return fail("next-phase did not advance");
    } else if (c == "next-color" && need(1)) {
      const int before = wb.frame();
      wb.stepColor();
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
  }
  return false;
}

}  // namespace cp::gui
