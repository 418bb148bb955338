// chromaplan-gui --benchmark-frames N: frame times of the real workbench in four modes,
// each measured over N frames in the same run: a run playing or idle, with the VTK views
// rendered on demand or every frame (the behaviour before rendering on demand).
#pragma once

#include <cstddef>
#include <vector>

namespace cp::views {
class RunPlayer;
}

namespace cp::gui {

class FrameBenchmark {
 public:
  explicit FrameBenchmark(long framesPerMode);
  // Before a frame: puts the player and the views into the mode this frame measures
  // (a playing run loops at its end).
  void beginFrame(views::RunPlayer& player);
  // Process CPU time so far, ms.
  static double cpuNow();
  // After it: the frame's wall time, the process's CPU time in it (all threads, llvmpipe's
  // included: less at the mercy of other processes than wall time), the VTK renders it did,
  // whether it was drawn (ImGuiSession::endFrame) and the share of the window it redrew.
  // False once done.
  bool endFrame(double ms, double cpuMs, long renders, bool drawn, double redrawn);
  // One line per mode: median and p90 wall time, median CPU time, renders per frame, share
  // of frames drawn, mean share of the window redrawn per drawn frame.
  void print(int width, int height) const;

 private:
  struct Mode {
    const char* name;
    bool playing, everyFrame;
    std::vector<double> ms, cpu;
    long renders = 0, drawn = 0;
    double redrawn = 0;
  };
  std::vector<Mode> modes_;
  long perMode_;
  long frame_ = 0;  // frames drawn, warm-up included
  std::size_t mode_ = 0;
};

}  // namespace cp::gui
