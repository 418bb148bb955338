// CMVision colors.txt: each color is an axis-aligned YUV box; a pixel's class is
// y_class[y] & u_class[u] & v_class[v] (one bit per color) and the lowest set
// bit (first color in the file) wins. Export approximates each Gaussian by the
// box mean +- k*sigma: correlations, the ellipsoidal shape, the unknown bound's
// corners and the MAP boundary between overlapping colors are lost.
#pragma once

#include <string>
#include <vector>

#include "chromaplan/color/map_bundle.hpp"

namespace cp::color {

struct YuvBox {
  int lo[3], hi[3];  // inclusive 0..255 per channel (Y, U=Cb, V=Cr)
};

// Box of one color: mean +- k sigma (floored variance), rounded and clamped. A
// color without statistics (imported map) gets the bounding box of its cells
// (lo > hi if it has none).
YuvBox boxForColor(const MapBundle& b, Label label, double k);

// Only enabled colors with a non-empty box are written, in label order.
std::string encodeCmvision(const MapBundle& b, double k = 2.0);

// Builds the map from the boxes at cell resolution: a cell (values 2i, 2i+1 on
// each axis) is in a box if either value is; overlaps go to the first color.
MapBundle decodeCmvision(const std::string& text, const std::string& source);

// The same box rule applied to arbitrary boxes (used by decode and tests).
void rasterizeBoxes(const std::vector<YuvBox>& boxes, ColorMap& map);

}  // namespace cp::color
