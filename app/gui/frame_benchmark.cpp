#include "frame_benchmark.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>

#include "chromaplan/views/redraw.hpp"
#include "chromaplan/views/run_player.hpp"

namespace cp::gui {

namespace {
// The modes take turns in blocks, so a change in the machine's load (other processes)
// falls on all of them alike. The first frames of a block are not measured: they still
// show the switch (the first idle frame draws the last played state).
constexpr long kBlock = 20, kSettle = 3, kWarmUp = 10;  // warm-up: shader compilation, first uploads
}  // namespace

FrameBenchmark::FrameBenchmark(long framesPerMode)
    : modes_{{"playing, draw every frame (before)", true, true, {}, {}},
             {"playing, draw on demand", true, false, {}, {}},
             {"idle, draw every frame (before)", false, true, {}, {}},
             {"idle, draw on demand", false, false, {}, {}}},
      perMode_(framesPerMode) {}

void FrameBenchmark::beginFrame(views::RunPlayer& player) {
  const Mode& m = modes_[mode_];
  views::setDrawEveryFrame(m.everyFrame);
  if (!m.playing) {
    player.setPlaying(false);
  } else if (!player.playing() && player.timeline()) {
    if (player.frame() + 1 >= player.timeline()->frameCount()) player.setFrame(0);
    player.setPlaying(true);
  }
}

double FrameBenchmark::cpuNow() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

bool FrameBenchmark::endFrame(double ms, double cpuMs, long renders, bool drawn, double redrawn) {
  const long inBlock = frame_ >= kWarmUp ? (frame_ - kWarmUp) % kBlock : -1;
  ++frame_;
  if (inBlock < 0) return true;
  Mode& m = modes_[mode_];
  if (inBlock >= kSettle && static_cast<long>(m.ms.size()) < perMode_) {
    m.ms.push_back(ms);
    m.cpu.push_back(cpuMs);
    m.renders += renders;
    m.drawn += drawn;
    if (drawn) m.redrawn += redrawn;
  }
  if (inBlock == kBlock - 1) {
    // Next mode that still needs frames.
    for (size_t k = 1; k <= modes_.size(); ++k) {
      const size_t next = (mode_ + k) % modes_.size();
      if (static_cast<long>(modes_[next].ms.size()) < perMode_) {
        mode_ = next;
        return true;
      }
    }
    views::setDrawEveryFrame(false);
    return false;
  }
  return true;
}

void FrameBenchmark::print(int width, int height) const {
  for (const Mode& m : modes_) {
    if (m.ms.empty()) continue;
    std::vector<double> v = m.ms, c = m.cpu;
    std::sort(v.begin(), v.end());
    std::sort(c.begin(), c.end());
    const double med = v[v.size() / 2], p90 = v[std::min(v.size() - 1, v.size() * 9 / 10)];
    std::printf(
        "benchmark: %s: %zu frames at %dx%d (all panels): median %.2f ms (%.1f fps), p90 %.2f ms, "
        "CPU median %.2f ms, %.2f VTK renders/frame, %.0f%% of frames drawn, %.0f%% of the window redrawn\n",
        m.name, v.size(), width, height, med, 1000.0 / med, p90, c[c.size() / 2],
        static_cast<double>(m.renders) / v.size(), 100.0 * static_cast<double>(m.drawn) / v.size(),
        m.drawn ? 100.0 * m.redrawn / static_cast<double>(m.drawn) : 0.0);
  }
}

}  // namespace cp::gui
