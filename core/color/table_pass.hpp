// Passes over all 2^21 cells of a color table, shared by the file formats.
//
// Every load, save, import and export runs at least one of these, so each is a
// branch-free loop (the compiler vectorises or pipelines it) and the slow search
// for the offending cell only happens when there is one to report. The fuzz build
// leaves the .cpp out of all instrumentation (tests/fuzz/bulk_loops.ignorelist): the
// loops have no input-dependent control flow for the fuzzer to learn from, and the
// `asan` preset checks them instead (tests/core/test_table_pass.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "chromaplan/color/color_map.hpp"

namespace cp::color {

using LabelLut = std::array<uint8_t, 256>;

// The largest byte of table[0, n).
uint8_t maxLabel(const uint8_t* table, size_t n);

// out[i] = lut[in[i]] for i in [0, n); true if flagged[in[i]] != 0 for some i.
bool translateLabels(const uint8_t* in, uint8_t* out, size_t n, const LabelLut& lut, const LabelLut& flagged);

// The first i with flagged[table[i]] != 0, or n.
size_t firstFlagged(const uint8_t* table, size_t n, const LabelLut& flagged);

// Cells per label (index 0 = unknown).
std::vector<size_t> labelCellCounts(const ColorMap& map);

}  // namespace cp::color
