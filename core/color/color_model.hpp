// The color model set: N named colors, each a 3D Gaussian with independent
// channels in YCbCr (Sridharan & Stone, Eq. 2), equal priors. Label 0 is
// unknown/background; label k (1..N) is colors()[k-1].
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "chromaplan/color/gauss_stats.hpp"
#include "chromaplan/color/ycbcr.hpp"

namespace cp::color {

constexpr int kMaxColors = 31;
using Label = uint8_t;

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

struct ColorModel {
  std::string name;
  Rgb display;          // color used for overlays/atlases
  GaussStats stats;     // learnt pixels (YCbCr, 0..255 units)
  bool enabled = true;  // takes part in the color map (RemoveFromMap clears it)
  bool valid = true;    // last Valid() check passed (informational)
};

struct ModelParams {
  // Unknown bound: a cell is labelled k only if its Mahalanobis distance to k is
  // <= unknownBound. d^2 ~ chi^2(3) for the color's own pixels, so 3.5 keeps
  // 99.3% of them while background far from every color stays 0. <= 0 or inf disables.
  double unknownBound = 3.5;
  // Variance floor per channel (units: code values^2). sigma >= 1.5 means a color
  // learnt from near-constant pixels still spans +-5 code values (+-2.5 cells) at
  // the default bound instead of a degenerate spike.
  double varianceFloor = 2.25;
  // Extra floor for Y only (0 = none). Luminance changes with illumination and
  // viewing angle far more than chroma, so a Gaussian learnt from one view needs a
  // wider Y spread to label the same surface elsewhere; the planner sets this.
  double lumaVarianceFloor = 0;
  // Relative sd of the light's intensity between the views a color is learnt from and
  // the views it is labelled in (0 = none; the planner sets it). Scaling the light by s
  // moves a pixel along the ray from the black point: Y - Y0, Cb - 128 and Cr - 128 all
  // scale by s. So the model's covariance is D + v v^T, with D the (floored) diagonal
  // variances and v = intensitySpread * (mean - black): a saturated pink seen darker
  // is darker AND less saturated, and nothing else. See docs/color-maps.md.
  double intensitySpread = 0;
};

class ColorModelSet {
 public:
  // Adds a color and returns its label. Throws InputError on duplicates, bad
  // names (checkColorName) or more than kMaxColors colors.
  Label add(const std::string& name, Rgb display);
  Label find(const std::string& name) const;  // 0 if absent (case-sensitive)
  size_t size() const { return colors_.size(); }

  ColorModel& at(Label label);  // label 1..N; throws std::out_of_range otherwise
  const ColorModel& at(Label label) const;
  const std::vector<ColorModel>& colors() const { return colors_; }

  // A color takes part in the map if enabled and it has at least one pixel.
  bool inMap(Label label) const;
  // Floored variance used everywhere the Gaussian is evaluated.
  double variance(Label label, int ch) const;
  // The intensity ray v of a color's covariance D + v v^T (zero if intensitySpread is 0).
  std::array<double, 3> intensityRay(Label label) const;
  // Variance of one channel's marginal: the floored variance plus the ray's part.
  double marginalVariance(Label label, int ch) const;
  // Squared Mahalanobis distance of (y,cb,cr) to a color under D + v v^T (Sherman-Morrison:
  // x'D^-1 x - (x'D^-1 v)^2 / (1 + v'D^-1 v); the diagonal distance when v = 0).
  double mahalanobis2(Label label, double y, double cb, double cr) const;

  ModelParams params;
  YcbcrConvention convention = YcbcrConvention::kBt601Full;  // how pixels were converted

 private:
  std::vector<ColorModel> colors_;
};

// ColorModelSet::mahalanobis2() of one color with its per-color constants (mean, floored
// variance, intensity ray, 1 + v'D^-1 v) taken once, for loops over pixels: the same
// arithmetic in the same order, so bit-identical to it (which is defined through it).
class Mahalanobis2 {
 public:
  Mahalanobis2(const ColorModelSet& set, Label label);
  double operator()(double y, double cb, double cr) const {
    const double x[3] = {y, cb, cr};
    double q = 0, l = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = x[c] - mean_[c];
      q += d * d / var_[c];
      l += d * ray_[c] / var_[c];
    }
    return q - l * l / rayDenominator_;
  }
  // log of the Gaussian's normalising constant, -1.5 log(2 pi) - 0.5 log det(D + v v^T)
  // (det = prod(D) (1 + v'D^-1 v)): the log density is logNorm() - d^2 / 2.
  double logNorm() const;

 private:
  double mean_[3], var_[3], ray_[3];
  double rayDenominator_;  // 1 + v'D^-1 v
};

// Throws InputError unless `name` is non-empty, valid UTF-8 and free of control
// characters (NUL would truncate it in C readers such as CMVision).
void checkColorName(const std::string& name);

// Display color for common robot-soccer names (white, green, orange, ...);
// other names get a deterministic hash color.
Rgb defaultDisplayColor(const std::string& name);

}  // namespace cp::color
