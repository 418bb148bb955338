// A PNG-able picture of a color map for people: a grid of Cb x Cr slices at
// evenly spaced Y values, each cell painted in its label's display color, with
// a caption per slice and a legend.
#pragma once

#include <opencv2/core.hpp>

#include "chromaplan/color/map_bundle.hpp"

namespace cp::color {

// 16 slices (Y cells 4, 12, ..., 124) in a 4x4 grid; Cb grows to the right, Cr
// grows upwards; each cell is `scale` pixels; unknown cells are dark grey.
cv::Mat renderAtlas(const MapBundle& b, int scale = 2);

}  // namespace cp::color
