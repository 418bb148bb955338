// What the Run control panel plays and what snapshots render "at" a time: a run
// as a sequence of states. The planner / log replayer will implement this (the
// lead's later `chromaplan-snapshot --at/--after-color/--end` just picks a frame
// of a RunTimeline built from a run log). Until then the GUI uses the scaffold
// timeline in views/scaffold/ (fake data, clearly labelled as such).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "view_data.hpp"

namespace cp::views {

struct RunState {
  int frame = 0;
  double time = 0;            // seconds of robot time
  std::string phase;          // e.g. "walking to target", "learning", "rotating"
  std::string currentColor;   // color being learnt
  FieldOverlay field;         // robot, target, path, trajectory, particles
  CameraFrameView camera;     // the frame the robot saw
  std::vector<GaussianDisplay> gaussians;  // one per color in the world's schedule
  std::vector<ColorSample> samples;        // labels index `gaussians`
};

class RunTimeline {
 public:
  virtual ~RunTimeline() = default;
  virtual std::string describe() const = 0;
  virtual int frameCount() const = 0;
  virtual double fps() const { return 30.0; }
  // Frame index of a named event, for --after-color NAME style lookups (-1 = none).
  virtual int frameAfterColor(const std::string& /*color*/) const { return -1; }
  virtual RunState state(int frame) const = 0;
  // True for placeholder data (shown in the UI so nobody mistakes it for a run).
  virtual bool scaffold() const { return false; }
};

}  // namespace cp::views
