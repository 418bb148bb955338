// LearnGaussParams / Valid / RemoveFromMap from Algorithm 1 of the paper.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"

namespace cp::color {

struct LearnOptions {
  // A candidate pixel is rejected if it lies within this many standard deviations
  // (Mahalanobis distance, floored variances) of any other known color. 3.5 equals
  // the default unknown bound: exactly the pixels a known neighbour could already
  // claim in the map are refused (justified in tests/core/test_learn_gauss.cpp).
  double otherColorDistance = 3.5;
  // kAccumulate folds the accepted pixels into the color's running statistics
  // (several frames of the same region); kReplace makes them the whole sample.
  enum class Mode { kAccumulate, kReplace } mode = Mode::kAccumulate;
};

struct LearnResult {
  int64_t candidate = 0;  // masked pixels considered
  int64_t accepted = 0;   // pixels added to the color's statistics
};

// Throws std::invalid_argument unless ycbcr is CV_8UC3 and mask CV_8UC1 of its size.
void checkImageAndMask(const cv::Mat& ycbcr, const cv::Mat& mask);

// ycbcr: CV_8UC3; mask: CV_8UC1 of the same size, nonzero = candidate region.
// "Other known colors" are those with pixels that are enabled, excluding `label`.
LearnResult learnGaussParams(ColorModelSet& set, Label label, const cv::Mat& ycbcr, const cv::Mat& mask,
                             const LearnOptions& opts = {});

// Valid(color): fraction of the expected region's pixels the map labels `label`.
double labelledFraction(const ColorMap& map, const cv::Mat& ycbcr, const cv::Mat& mask, Label label);

// 0.6: most of a correctly learnt region must come out in its color, while
// vignetting/shadowed corners of a region (commonly 20-30% on the ERS-7) may miss.
constexpr double kDefaultValidFraction = 0.6;
bool isValid(const ColorMap& map, const cv::Mat& ycbcr, const cv::Mat& mask, Label label,
             double minFraction = kDefaultValidFraction);

// RemoveFromMap: disables the color, marks it invalid and rebuilds the map.
void removeFromMap(ColorModelSet& set, Label label, ColorMap& map);

}  // namespace cp::color
