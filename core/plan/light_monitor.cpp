#include "chromaplan/plan/light_monitor.hpp"

#include <algorithm>
#include <cstdio>

namespace cp {

bool LightMonitor::observe(double t, const std::vector<ColorEvidence>& evidence) {
  // A frame diverges when every armed color with enough pixels is mostly outside:
  // a change of light moves all colors at once, a pose error or a shadow only some.
  for (const auto& e : evidence)
    if (e.pixels >= opt_.minPixels / 3 &&
        static_cast<double>(e.otherColor) >= opt_.otherColorFraction * static_cast<double>(e.pixels))
      return false;  // a wrong pose: no evidence, the run neither grows nor ends
  // A color seen for the first time takes its calm level from the frame, unless every color
  // in it is off its model the same way: that is a change of light (or a far, evenly darker
  // part of the field), not where a color always is.
  const auto offBy = [&](double r) { return r >= opt_.lumaRatio || r <= 1.0 / opt_.lumaRatio; };
  const auto toModelOf = [](const ColorEvidence& e) {
    return std::max(1.0, e.sumY / static_cast<double>(e.pixels) - 16.0) / std::max(1.0, e.modelY - 16.0);
  };
  int seen = 0, allDarker = 0, allBrighter = 0;
  for (const auto& e : evidence) {
    if (e.pixels < opt_.minPixels / 3 || e.pixels == 0) continue;
    ++seen;
    allDarker += toModelOf(e) <= 1.0 / opt_.lumaRatio;
    allBrighter += toModelOf(e) >= opt_.lumaRatio;
  }
  const bool sameWayOff = seen >= 2 && (allDarker == seen || allBrighter == seen);
  int64_t pixels = 0, outside = 0;
  int armed = 0, diverging = 0;
  bool darker = false, brighter = false;
  std::vector<const ColorEvidence*> counted;
  for (const auto& e : evidence) {
    if (e.pixels < opt_.minPixels / 3 || e.pixels == 0) continue;
    const size_t k = indexOf(e.color);
    const double share = static_cast<double>(e.outside) / static_cast<double>(e.pixels);
    const double toModel = toModelOf(e);
    double& level = calmLevel_[k];
    const double ratio = level > 0 ? toModel / level : toModel;
    // Off its calm level and off its model alike: a change of light moves the color away from
    // both, a far, dimmer part of the field only from where the robot last looked.
    const bool lumaOff = offBy(ratio) && offBy(toModel);
    const bool off = share >= opt_.alarmFraction || lumaOff;
    // Brighter and darker at once is no change of light (a pose error, a far shadowed
    // part of the field): within 5% of its calm level a color agrees with either.
    darker |= ratio < 0.95;
    brighter |= ratio > 1.05;
    if (lastCalm_[k] == kArmedUnseen) lastCalm_[k] = t;  // armed by learning: the window starts now
    const bool wasArmed = t - lastCalm_[k] <= opt_.calmWindow;
    if (share < opt_.calmFraction && (!lumaOff || (level <= 0 && !sameWayOff))) {
      lastCalm_[k] = t;
      level = level > 0 ? level + opt_.calmLevelWeight * (toModel - level) : toModel;
    }
    if (!wasArmed) continue;
    ++armed;
    diverging += off;
    pixels += e.pixels;
    outside += e.outside;
    counted.push_back(&e);
  }
  if (armed < std::max(1, opt_.minColors) || pixels < opt_.minPixels)
    return false;  // no evidence: the run neither grows nor ends
  lastFraction_ = static_cast<double>(outside) / static_cast<double>(pixels);
  if (diverging < armed || (darker && brighter)) {
    runStart_ = -1;
    runFrames_ = 0;
    raised_ = false;
    return false;
  }
  if (runStart_ < 0) runStart_ = t;
  ++runFrames_;
  if (raised_ || runFrames_ < opt_.minFrames || t - runStart_ < opt_.sustain) return false;
  raised_ = true;
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.0f%% of known regions' pixels outside their colors for %.1f s (",
                100 * lastFraction_, t - runStart_);
  trigger_ = buf;
  bool first = true;
  for (const ColorEvidence* e : counted) {
    std::snprintf(buf, sizeof buf, "%s%s %.0f%% outside, Y x%.2f", first ? "" : ", ", e->color.c_str(),
                  100.0 * static_cast<double>(e->outside) / static_cast<double>(e->pixels),
                  std::max(1.0, e->sumY / static_cast<double>(e->pixels) - 16.0) / std::max(1.0, e->modelY - 16.0));
    trigger_ += buf;
    first = false;
  }
  trigger_ += ")";
  return true;
}

size_t LightMonitor::indexOf(const std::string& color) {
  size_t k = 0;
  while (k < names_.size() && names_[k] != color) ++k;
  if (k == names_.size()) {
    names_.push_back(color);
    lastCalm_.push_back(-1e9);
    calmLevel_.push_back(0);
  }
  return k;
}

void LightMonitor::arm(const std::string& color) {
  const size_t k = indexOf(color);
  lastCalm_[k] = kArmedUnseen;
}

void LightMonitor::reset() {
  names_.clear();
  lastCalm_.clear();
  calmLevel_.clear();
  runStart_ = -1;
  runFrames_ = 0;
  raised_ = false;
  lastFraction_ = 0;
}

}  // namespace cp
