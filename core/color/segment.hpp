// Segmentation: a YCbCr frame through the color map gives a label image.
#pragma once

#include <opencv2/core.hpp>

#include "chromaplan/color/color_map.hpp"

namespace cp::color {

// ycbcr: CV_8UC3 (Y, Cb, Cr). labels: CV_8UC1 of the same size (reallocated if needed).
void segment(const ColorMap& map, const cv::Mat& ycbcr, cv::Mat& labels);
cv::Mat segment(const ColorMap& map, const cv::Mat& ycbcr);

// Color-coded rendering of a label image: each label in its display color,
// label 0 black. If `under` (BGR, same size) is given, colors are blended over
// it with weight alpha and unknown pixels show the image unchanged.
cv::Mat renderLabels(const ColorModelSet& set, const cv::Mat& labels, const cv::Mat& under = cv::Mat(),
                     double alpha = 0.6);

}  // namespace cp::color
