// Segmentation: a YCbCr frame through the color map gives a label image.
#pragma once

#include <opencv2/core.hpp>

#include "chromaplan/color/color_map.hpp"

namespace cp::color {

// ycbcr: CV_8UC3 (Y, Cb, Cr). labels: CV_8UC1 of the same size (reallocated if needed).
void segment(const ColorMap& map, const cv::Mat& ycbcr, cv::Mat& labels);
cv::Mat segment(const ColorMap& map, const cv::Mat& ycbcr);

// How unknown (label 0) pixels look when labels are blended over a photo.
enum class UnknownStyle {
  kPhoto,  // the photo unchanged (the GUI's overlays)
  kHatch,  // the photo darkened under a dark diagonal hatch, so an unlabelled
           // field never passes for a green-tinted one (`segment --blend`)
};

// Color-coded rendering of a label image: each label in its display color,
// label 0 black. If `under` (BGR, same size) is given, colors are blended over
// it with weight alpha and unknown pixels are drawn as `unknown` says.
cv::Mat renderLabels(const ColorModelSet& set, const cv::Mat& labels, const cv::Mat& under = cv::Mat(),
                     double alpha = 0.6, UnknownStyle unknown = UnknownStyle::kPhoto);

// The kHatch look: pixel (x, y) is on a stripe, drawn kHatchGrey, when
// (x + y) % kHatchPeriod < kHatchWidth; elsewhere the photo scaled by kHatchDim.
// Grey 48 stays visible over black and is darker than any dimmed light pixel.
constexpr int kHatchPeriod = 8, kHatchWidth = 2;
constexpr uint8_t kHatchGrey = 48;
constexpr double kHatchDim = 0.4;

}  // namespace cp::color
