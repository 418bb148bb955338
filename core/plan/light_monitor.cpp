#include "chromaplan/plan/light_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cp {

bool LightMonitor::observe(double t, const std::vector<ColorEvidence>& evidence) {
  // A frame diverges when every armed color with enough pixels is mostly outside:
  // a change of light moves all colors at once, a pose error or a shadow only some.
  int64_t pixels = 0, outside = 0, largest = 0;
  int armed = 0, diverging = 0;
  bool darker = false, brighter = false, step = true;
  std::vector<const ColorEvidence*> counted;
  for (const auto& e : evidence) {
    if (e.pixels < opt_.minPixels / 3 || e.pixels == 0) continue;
    size_t k = 0;
    while (k < names_.size() && names_[k] != e.color) ++k;
    if (k == names_.size()) {
      names_.push_back(e.color);
      base_.emplace_back();
    }
    Baseline& b = base_[k];
    const double n = static_cast<double>(e.pixels);
    const double share = static_cast<double>(e.outside) / n;
    const double sat = static_cast<double>(e.saturated) / n;
    const double ratio = std::max(1.0, e.sumY / n - 16.0) / std::max(1.0, e.modelY - 16.0);
    const double luma = std::max(1.0, e.sumY / n - 16.0);
    const double cb = (e.sumCb / n - 128.0) / luma, cr = (e.sumCr / n - 128.0) / luma;
    const bool trusted = b.frames >= opt_.baselineFrames;
    const bool moved = !trusted || share >= b.outside + opt_.calmMargin;
    const bool chromaMoved = trusted && std::hypot(cb - b.cb, cr - b.cr) >= opt_.chromaShift;
    const bool tinted = chromaMoved && share >= b.outside + opt_.calmMargin / 3;
    const bool saturating = trusted && sat >= b.saturated + opt_.saturationMargin;
    // With intensity-ray models a dimmer light keeps most pixels inside their colors,
    // so the Y ratio must also count without pixels leaving them - but only for a step:
    // right after a calm frame and in the same view (about as many pixels), Y off its
    // calm level by lumaRatio and the chroma relative to luma moved by chromaShift with
    // it. A darker view of another part of the field (fewer, farther pixels) is light
    // varying over the field.
    const double rel = ratio / b.ratio;
    const bool lumaStep = rel >= opt_.lumaRatio || rel <= 1.0 / opt_.lumaRatio;
    const bool calmJustBefore = t - b.lastCalm <= opt_.stepWindow;
    const bool sameView = calmJustBefore && e.pixels <= 2 * b.lastPixels && 2 * e.pixels >= b.lastPixels;
    if (sameView && lumaStep && chromaMoved) b.stepped = true;
    const bool darkOrBright =
        ((ratio >= opt_.lumaRatio || ratio <= 1.0 / opt_.lumaRatio) && moved) || (b.stepped && lumaStep);
    const bool off = (share >= opt_.alarmFraction && moved) || darkOrBright || saturating || tinted;
    // Brighter and darker at once is no change of light (a pose error, a far shadowed
    // part of the field): within 5% of its model a color agrees with either.
    darker |= ratio < 0.95 && !saturating;
    brighter |= ratio > 1.05 || saturating;
    const bool wasArmed = t - b.lastCalm <= opt_.calmWindow;
    if (share < opt_.calmFraction && !off) {
      b.lastCalm = t;
      b.lastPixels = e.pixels;
      b.stepped = false;
      const double a = std::max(opt_.baselineRate, 1.0 / ++b.frames);
      b.outside += a * (share - b.outside);
      b.ratio += a * (ratio - b.ratio);
      b.saturated += a * (sat - b.saturated);
      b.cb += a * (cb - b.cb);
      b.cr += a * (cr - b.cr);
    }
    if (!wasArmed) continue;
    ++armed;
    diverging += off;
    pixels += e.pixels;
    outside += e.outside;
    if (e.carpet) largest = std::max(largest, e.pixels);
    step &= calmJustBefore;
    counted.push_back(&e);
  }
  if ((armed < std::max(1, opt_.minColors) && (armed < 1 || largest < opt_.singleColorPixels)) ||
      pixels < opt_.minPixels)
    return false;  // no evidence: the run neither grows nor ends
  lastFraction_ = static_cast<double>(outside) / static_cast<double>(pixels);
  if (diverging < armed || (darker && brighter)) {
    runStart_ = -1;
    runFrames_ = 0;
    raised_ = false;
    return false;
  }
  if (runStart_ < 0) {
    runStart_ = t;
    runStep_ = step;
  }
  // One color alone must also change at once: light that varies over the field
  // (a gradient, a lamp) changes the carpet gradually as the robot walks and looks
  // around, a change of light from one frame to the next.
  if (armed < opt_.minColors && !runStep_) {
    runStart_ = -1;
    runFrames_ = 0;
    raised_ = false;
    return false;
  }
  ++runFrames_;
  if (raised_ || runFrames_ < opt_.minFrames || t - runStart_ < opt_.sustain) return false;
  raised_ = true;
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.0f%% of known regions' pixels outside their colors for %.1f s (",
                100 * lastFraction_, t - runStart_);
  trigger_ = buf;
  bool first = true;
  for (const ColorEvidence* e : counted) {
    const double n = static_cast<double>(e->pixels);
    std::snprintf(buf, sizeof buf, "%s%s %.0f%% outside, Y x%.2f", first ? "" : ", ", e->color.c_str(),
                  100.0 * static_cast<double>(e->outside) / n,
                  std::max(1.0, e->sumY / n - 16.0) / std::max(1.0, e->modelY - 16.0));
    trigger_ += buf;
    if (e->saturated > 0) {
      std::snprintf(buf, sizeof buf, ", %.0f%% saturated", 100.0 * static_cast<double>(e->saturated) / n);
      trigger_ += buf;
    }
    first = false;
  }
  trigger_ += ")";
  return true;
}

void LightMonitor::reset() {
  names_.clear();
  base_.clear();
  runStart_ = -1;
  runFrames_ = 0;
  raised_ = false;
  lastFraction_ = 0;
}

}  // namespace cp
