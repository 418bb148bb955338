// The pixel inspector behind the Camera panel (issue 11): what a hovered pixel
// is (Y, Cb, Cr, its label in the map shown, its Mahalanobis distance to each
// color) and the map correction a box of pixels makes. No GL, VTK or ImGui.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/color/color_model.hpp"
#include "chromaplan/color/map_corrections.hpp"

namespace cp::views {

struct PixelInfo {
  int y = 0, cb = 0, cr = 0;
  color::Label label = 0;        // in the map shown
  std::vector<double> distance;  // per color (label - 1): Mahalanobis distance; < 0 if it has no pixels
};

// The pixel (x, y) of a CV_8UC3 YCbCr image; false if outside it.
bool inspectPixel(const cv::Mat& ycbcr, int x, int y, const color::ColorMap& map, const color::ColorModelSet& set,
                  PixelInfo& out);

// "These pixels' cells -> label": the cells of every pixel in `box` (clipped to the image).
color::MapCorrection correctionOfBox(const cv::Mat& ycbcr, const cv::Rect& box, color::Label label);

}  // namespace cp::views
