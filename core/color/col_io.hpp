// UT Austin Villa raw .col color table: 128^3 = 2,097,152 bytes, one byte per
// cell, index ((y>>1)<<14)|((u>>1)<<7)|(v>>1) - the same layout as ColorMap.
// Their label numbers: 0 UNDEFINED, 1 FIELD_GREEN, 2 WHITE, 3 ORANGE, 4 PINK,
// 5 BLUE, 6 YELLOW, 7 ROBOT_WHITE. Our colors are mapped by name.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "chromaplan/color/map_bundle.hpp"

namespace cp::color {

// Our default names for their numbers 1..7 (index 0 unused).
const std::vector<std::string>& utColNames();

// UT number for one of our color names (case-insensitive; '_', '-' and spaces
// ignored; "green" and "field_green" both give 1). -1 if it has no UT number.
int utColNumber(const std::string& name);

enum class ColUnmapped {
  kError,      // refuse to export a map containing a color with no UT number
  kUndefined,  // write such colors as 0 UNDEFINED
};

std::vector<uint8_t> encodeCol(const MapBundle& bundle, ColUnmapped policy = ColUnmapped::kError);

// names[i] names table value i+1; empty = utColNames() (values 1..7). Our label
// k is table value k, so labels survive a round trip unchanged. The imported
// colors carry no Gaussian statistics.
MapBundle decodeCol(const std::vector<uint8_t>& bytes, const std::string& source,
                    const std::vector<std::string>& names = {});

}  // namespace cp::color
