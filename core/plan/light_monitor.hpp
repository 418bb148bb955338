// Detects a change of light from known regions (beyond the paper). Each image
// at a well-localized pose yields, per known color, how many of the pixels its
// regions must show lie outside that color's Gaussian. Under the light the
// colors were learnt in, most are inside; when the light changes, most fall
// outside at once, for every color. A sustained run of such frames - not one
// blurred or badly localized frame - raises the alarm. A frame whose regions show
// other learnt colors is a pose error and is left out.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cp {

struct LightMonitorOptions {
  double outsideBound = 3.5;    // Mahalanobis distance beyond which a pixel is "outside" its color
  double alarmFraction = 0.45;  // a color diverges when this share of its sampled pixels is outside,
  double lumaRatio = 1.25;  // or when their mean Y (above black, 16) is this factor off its model and its calm level
  // The calm level: the ratio of the color's mean Y to its model's on calm frames, a running
  // mean with this weight per frame. Lines seen far away are darker than the wall white was
  // learnt from, every time; a change of light moves the ratio from where it was, so that is
  // what is compared (a step of light is a step of the ratio; a slow walk through a lit
  // field's gradient moves the calm level along with it).
  double calmLevelWeight = 0.05;
  double sustain = 1.0;       // robot seconds of diverging frames, with no calm frame between
  int minFrames = 3;          // and at least this many of them
  int minPixels = 150;        // a frame with fewer sampled pixels is no evidence either way
  int minColors = 2;          // armed colors a frame needs: one color alone may just be a shadow
  double calmFraction = 0.3;  // a color whose share outside is below this matched its regions
  double calmWindow = 10.0;   // robot seconds a calm frame keeps its color armed
  // A frame in which this share of some color's sampled pixels is confidently another learnt
  // color (by the strict single-view map) is no evidence either way: the pose is wrong, not the
  // light. A change of light makes a region's pixels unknown or darker, seldom another color;
  // a pose 0.5 m off puts the carpet into a line's projection.
  double otherColorFraction = 0.25;
};

struct ColorEvidence {
  std::string color;
  int64_t pixels = 0, outside = 0;
  double sumY = 0;         // of the sampled pixels
  double modelY = 0;       // the color's learnt mean Y
  int64_t otherColor = 0;  // sampled pixels that the strict map gives another learnt color
};

class LightMonitor {
 public:
  explicit LightMonitor(const LightMonitorOptions& opt = {}) : opt_(opt) {}
  // One frame's evidence; returns true when the alarm is raised (once per run of frames).
  bool observe(double t, const std::vector<ColorEvidence>& evidence);
  void reset();  // forget the current run (after relearning, the models are new)
  // A color learnt (or relearnt) from its region matched it: it is armed, and its calm window
  // starts when it is next seen, its calm level still to be measured. Without this, a change
  // of light soon after learning, before the robot looked at known regions again, found no
  // armed color to judge.
  void arm(const std::string& color);
  const std::string& trigger() const { return trigger_; }  // why the last alarm was raised
  double lastFraction() const { return lastFraction_; }    // outside share of the last counted frame
  const LightMonitorOptions& options() const { return opt_; }

 private:
  LightMonitorOptions opt_;
  std::vector<std::string> names_;  // colors seen so far, index into lastCalm_
  std::vector<double> lastCalm_;    // robot time each color last matched its regions
  std::vector<double> calmLevel_;   // each color's calm ratio of mean Y to its model's (0: none yet)
  double runStart_ = -1;            // first diverging frame of the current run; -1: none
  int runFrames_ = 0;
  bool raised_ = false;  // the current run already raised its alarm
  double lastFraction_ = 0;
  std::string trigger_;

  size_t indexOf(const std::string& color);      // adds a color not seen yet
  static constexpr double kArmedUnseen = 1e300;  // lastCalm_ of a color armed but not seen since
};

}  // namespace cp
