// Hand corrections on top of a learnt color map, as SSL-Vision's LUT painting
// does: an ordered list of edits, each "these cells -> label L" (L = a color,
// or 0 = removed from the map). They are applied after the map is built from
// the models, so a rebuild keeps them; a later edit wins over an earlier one.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "chromaplan/color/color_map.hpp"

namespace cp::color {

struct MapCorrection {
  Label label = 0;              // 0 = removed from the map
  std::vector<uint32_t> cells;  // ColorMap cell indices, strictly increasing
  bool operator==(const MapCorrection& o) const { return label == o.label && cells == o.cells; }
};

using MapCorrections = std::vector<MapCorrection>;

// A correction of the cells holding these YCbCr pixels (any order, repeats allowed).
MapCorrection correctionOfPixels(const std::vector<std::array<uint8_t, 3>>& ycbcr, Label label);
// Sorts and deduplicates the cells (the form every file stores).
void normalize(MapCorrection& c);

void applyCorrections(const MapCorrections& corrections, ColorMap& map);
size_t correctedCellCount(const MapCorrections& corrections);  // cells counted once per edit

// Throws InputError naming `source` and the correction (1-based) unless every
// label is 0..colorCount and every correction has 1..2^21 strictly increasing cells < 2^21.
void checkCorrections(const MapCorrections& corrections, size_t colorCount, const std::string& source);

}  // namespace cp::color
