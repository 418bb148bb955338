// Detects a change of light from known regions (beyond the paper). Each image
// at a well-localized pose yields, per known color, how many of the pixels its
// regions must show lie outside that color's Gaussian. Under the light the
// colors were learnt in, most are inside; when the light changes, most fall
// outside at once, for every color. A sustained run of such frames - not one
// blurred or badly localized frame - raises the alarm.
//
// Light is not even over a field (lamps, gradients, views from far away), so a
// color is also compared with its own calm baseline: the share outside and the
// share saturated it showed in its recent calm frames. A color diverges only
// when it moved away from that baseline, not merely from its model.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cp {

struct LightMonitorOptions {
  double outsideBound = 3.5;    // Mahalanobis distance beyond which a pixel is "outside" its color
  double alarmFraction = 0.45;  // a color diverges when this share of its sampled pixels is outside,
  double lumaRatio = 1.25;      // or when their mean Y (above black, 16) is this factor off its model's
  double sustain = 1.0;         // robot seconds of diverging frames, with no calm frame between
  int minFrames = 3;            // and at least this many of them
  int minPixels = 150;          // a frame with fewer sampled pixels is no evidence either way
  int minColors = 2;            // armed colors a frame needs: one color alone may just be a shadow
  double calmFraction = 0.3;    // a color whose share outside is below this matched its regions
  double calmWindow = 10.0;     // robot seconds a calm frame keeps its color armed
  // A darker or brighter mean alone is not enough: the share outside must also be this much above the
  // color's calm level (light that varies over a field changes the mean, but pixels stay in their color).
  double calmMargin = 0.15;
  // Brighter light saturates white: a share of pixels at or above saturationY this much above the
  // color's calm level is a brighter scene, even if the saturated pixels stay inside the color.
  double saturationMargin = 0.25;
  int saturationY = 250;
  // A warmer or colder light tints every color: its chroma relative to its luma, (Cb-128)/(Y-16) and
  // (Cr-128)/(Y-16), which dimming leaves alone, this far from the color's calm level, with the share
  // outside up by at least a third of calmMargin (a tint that leaves every pixel inside is no change).
  double chromaShift = 0.08;
  // The carpet is almost always in view: one armed color with this many carpet pixels is evidence on
  // its own (a goal or a beacon alone may be in a shadow).
  int singleColorPixels = 2000;
  double baselineRate = 0.2;  // weight of each calm frame in a color's calm baseline
  // A run of diverging frames with one color alone counts only if it began within this many robot
  // seconds of that color's last calm frame.
  double stepWindow = 0.7;
  int baselineFrames = 5;  // calm frames before a baseline is trusted; until then only the model counts
  // Beyond a well-localized pose (2x the planner's localizedSd), up to this many times it,
  // only the carpet is sampled: it lies under the robot wherever it stands.
  double carpetSlack = 5.0;
};

struct ColorEvidence {
  std::string color;
  int64_t pixels = 0, outside = 0;
  double sumY = 0;              // of the sampled pixels
  double modelY = 0;            // the color's learnt mean Y
  int64_t saturated = 0;        // sampled pixels at or above LightMonitorOptions::saturationY
  double sumCb = 0, sumCr = 0;  // of the sampled pixels
  bool carpet = false;          // some of them are the carpet's
};

class LightMonitor {
 public:
  explicit LightMonitor(const LightMonitorOptions& opt = {}) : opt_(opt) {}
  // One frame's evidence; returns true when the alarm is raised (once per run of frames).
  bool observe(double t, const std::vector<ColorEvidence>& evidence);
  void reset();  // forget the current run (after relearning, the models are new)
  const std::string& trigger() const { return trigger_; }  // why the last alarm was raised
  double lastFraction() const { return lastFraction_; }    // outside share of the last counted frame
  const LightMonitorOptions& options() const { return opt_; }

 private:
  LightMonitorOptions opt_;
  std::vector<std::string> names_;  // colors seen so far, index into base_
  struct Baseline {
    double lastCalm = -1e9;  // robot time the color last matched its regions
    double outside = 0;      // its share outside, Y ratio and share saturated in calm frames (moving averages)
    double ratio = 1;
    double saturated = 0;
    double cb = 0, cr = 0;   // calm chroma relative to luma
    int frames = 0;          // calm frames averaged so far
    int64_t lastPixels = 0;  // sampled pixels in the last calm frame
    bool stepped = false;    // Y and chroma stepped off the calm level in the same view since then
  };
  std::vector<Baseline> base_;  // per entry of names_
  double runStart_ = -1;        // first diverging frame of the current run; -1: none
  int runFrames_ = 0;
  bool runStep_ = false;  // the current run began right after a calm frame of every color in it
  bool raised_ = false;   // the current run already raised its alarm
  double lastFraction_ = 0;
  std::string trigger_;
};

}  // namespace cp
