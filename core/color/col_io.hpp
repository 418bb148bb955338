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

// A color without cells (never learnt) writes nothing and never fails. `notes`
// (if given) names colors written as UNDEFINED and the --names that import
// needs to give back our labels.
std::vector<uint8_t> encodeCol(const MapBundle& bundle, ColUnmapped policy = ColUnmapped::kError,
                               std::vector<std::string>* notes = nullptr);

// names[k-1] becomes our label k: "name" is found in the table by its UT
// number (utColNumber), "name=K" by table value K. Empty = utColNames() (label
// k = table value k). A table value no name claims is an error. The imported
// colors carry no Gaussian statistics.
MapBundle decodeCol(const std::vector<uint8_t>& bytes, const std::string& source,
                    const std::vector<std::string>& names = {});

// The same two, writing into `out` and reusing its storage, so a loop over many
// tables (the fuzz target) allocates no 2 MiB block per table. If decoding
// throws, `out` holds no usable map.
void encodeCol(const MapBundle& bundle, ColUnmapped policy, std::vector<std::string>* notes, std::vector<uint8_t>& out);
void decodeCol(const std::vector<uint8_t>& bytes, const std::string& source, const std::vector<std::string>& names,
               MapBundle& out);

}  // namespace cp::color
