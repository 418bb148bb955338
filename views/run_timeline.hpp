// What the Run control panel plays and what snapshots render "at" a time: a run
// as a sequence of states. views/recorded_run.hpp implements it from a live
// learning run (runLearning's onFrame) or a replayed run log.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "chromaplan/views/view_data.hpp"

namespace cp::color {
class ColorModelSet;
}

namespace cp::views {

// Per schedule color, at one frame (Colors panel, progress plots).
struct ColorProgressView {
  std::string name;
  Rgb rgb{128, 128, 128};
  bool learnt = false, valid = false, gaveUp = false, active = false;
  int attempts = 0;
  long long pixels = 0;  // pixels in the Gaussian
  double timeToLearn = 0;
};

// Something that happened in a run, drawn as a tick on the Run control's timeline and
// named in its tooltip (views/run/timeline_events.hpp computes them from the frames).
enum class TimelineEventKind {
  Phase,        // the planner entered another phase
  ColorLearnt,  // a color's turn ended with a valid Gaussian (also a relearnt color)
  ColorFailed,  // a color's turn was given up, or its Gaussian failed Valid() and is searched again
  Lost,         // localization lost (or the body blocked): the planner re-localizes
  Relocalized,  // the re-localization ended
  Relearn,      // a change of light was detected: every color is relearnt
  RelearnEnd,   // the relearning episode closed
};

struct TimelineEvent {
  int frame = 0;
  double time = 0;  // robot seconds
  TimelineEventKind kind = TimelineEventKind::Phase;
  std::string color;       // the color concerned ("" if none)
  Rgb rgb{160, 160, 160};  // tick color: the color's display color, else one per kind
  std::string label;       // the tooltip's text
};

struct RunState {
  int frame = 0;
  double time = 0;                         // seconds of robot time
  std::string phase;                       // planner phase (SelectColor, Walk, Search, Learn, ...)
  std::string currentColor;                // color being learnt
  std::string event;                       // planner's last event text
  std::string target;                      // target object id
  double timeInColor = 0, timeLimit = 0;   // Time - Time_st, Time[Color]
  double rotation = 0, rotationLimit = 0;  // RotationAngle, Ang_th (radians)
  int colorsDone = 0, colorsTotal = 0;     // Algorithm 1's i, schedule size
  int recoveries = 0;
  FieldOverlay field;                       // robot, target, path, trajectory, particles
  CameraFrameView camera;                   // the frame the robot saw
  std::vector<GaussianDisplay> gaussians;   // one per color in the world's schedule
  std::vector<ColorSample> samples;         // labels index `gaussians`
  std::vector<ColorProgressView> progress;  // one per schedule color
};

class RunTimeline {
 public:
  virtual ~RunTimeline() = default;
  virtual std::string describe() const = 0;
  virtual int frameCount() const = 0;
  virtual double fps() const { return 30.0; }
  virtual double timeOf(int /*frame*/) const { return 0; }
  // Frame index of a named event, for --after-color NAME style lookups (-1 = none):
  // the first frame at which the color's turn has ended (learnt, or given up).
  virtual int frameAfterColor(const std::string& /*color*/) const { return -1; }
  // A frame at which the color's pixels are being learnt (phase Learn, candidate found,
  // image kept): the first such frame (-1 = none).
  virtual int frameLearning(const std::string& /*color*/) const { return -1; }
  // First frame with timestamp >= t (clamped).
  virtual int frameAtTime(double /*t*/) const { return 0; }
  // Next frame (> f) where the phase / the current color changes; -1 if none.
  virtual int nextPhaseFrame(int /*f*/) const { return -1; }
  virtual int nextColorFrame(int /*f*/) const { return -1; }
  virtual RunState state(int frame) const = 0;
  // Color models (Gaussians + display colors) as they were at `frame`; null if unknown.
  virtual std::shared_ptr<const color::ColorModelSet> modelsAt(int /*frame*/) const { return nullptr; }
  // Pixel count per schedule color over time (for plots): series[color][sample], at times().
  virtual const std::vector<std::vector<float>>* progressSeries() const { return nullptr; }
  virtual const std::vector<float>* progressTimes() const { return nullptr; }
  // The run's events in frame order (timeline ticks); null if unknown.
  virtual const std::vector<TimelineEvent>* events() const { return nullptr; }
};

}  // namespace cp::views
