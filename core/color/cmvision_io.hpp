// CMVision colors.txt: each color is an axis-aligned YUV box; a pixel's class is
// y_class[y] & u_class[u] & v_class[v] (one bit per color) and the lowest set
// bit (first color in the file) wins. A box cannot hold the ellipsoidal
// Gaussian, the unknown bound's shape or the MAP boundary between colors, so
// export chooses, per color, the box that agrees best with the map's cells.
#pragma once

#include <string>
#include <vector>

#include "chromaplan/color/map_bundle.hpp"

namespace cp::color {

struct YuvBox {
  int lo[3], hi[3];  // inclusive 0..255 per channel (Y, U=Cb, V=Cr)
};

// The box mean +- k sigma (floored variance), clamped and widened to whole
// cells (lo even, hi odd). Only for colors with statistics.
YuvBox boxForColor(const MapBundle& b, Label label, double k);

// Writes learnt colors in label order. k <= 0 (default): each color's box is
// the one with the most of its cells minus other cells, ignoring cells an
// earlier box already takes (exact search), then shrunk to the cells it wins;
// k > 0: mean +- k sigma. Boxes are whole cells, so import gives the same
// cells and export again the same file. Spaces in names become '_'. `notes`
// gets what was left out or renamed and the cell agreement with the map.
std::string encodeCmvision(const MapBundle& b, double k = 0, std::vector<std::string>* notes = nullptr);

// Fraction of the cells labelled by the map or by the boxes (rasterised, first
// wins; boxes[i] stands for labels[i]) on which the two agree.
double boxAgreement(const MapBundle& b, const std::vector<YuvBox>& boxes, const std::vector<Label>& labels);

// Builds the map from the boxes at cell resolution: a cell (values 2i, 2i+1 on
// each axis) is in a box only if both values are, so the map never claims a
// value CMVision does not; overlaps go to the first color. `warnings` gets
// what loads here but CMVision would misread (no blank line before [Thresholds]).
MapBundle decodeCmvision(const std::string& text, const std::string& source,
                         std::vector<std::string>* warnings = nullptr);

// The same box rule applied to arbitrary boxes (used by decode and tests).
void rasterizeBoxes(const std::vector<YuvBox>& boxes, ColorMap& map);

}  // namespace cp::color
