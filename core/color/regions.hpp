// Connected regions per color (CMVision style): run-length encode each row,
// join runs of the same label that touch on adjacent rows with union-find, and
// accumulate area, bounding box and centroid per component. Label 0 is ignored.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/color/color_model.hpp"

namespace cp::color {

struct Region {
  Label label = 0;
  int x = 0, y = 0, width = 0, height = 0;  // bounding box (inclusive extent = width x height)
  int64_t area = 0;                         // pixel count
  double cx = 0, cy = 0;                    // centroid (mean pixel x, y)
  int firstX = 0;                           // column of the first pixel (in row y): a seed inside
};

// connectivity 8 (default, like cv::connectedComponents) or 4. Regions are
// returned in raster order of their first (top-most, then left-most) pixel.
std::vector<Region> findRegions(const cv::Mat& labels, int connectivity = 8);

}  // namespace cp::color
