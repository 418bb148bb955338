#include "chromaplan/color/table_pass.hpp"

namespace cp::color {

uint8_t maxLabel(const uint8_t* table, size_t n) {
  uint8_t top = 0;
  for (size_t i = 0; i < n; ++i) top = table[i] > top ? table[i] : top;
  return top;
}

bool translateLabels(const uint8_t* in, uint8_t* out, size_t n, const LabelLut& lut, const LabelLut& flagged) {
  uint8_t any = 0;
  for (size_t i = 0; i < n; ++i) {
    out[i] = lut[in[i]];
    any |= flagged[in[i]];
  }
  return any != 0;
}

size_t firstFlagged(const uint8_t* table, size_t n, const LabelLut& flagged) {
  size_t i = 0;
  while (i < n && !flagged[table[i]]) ++i;
  return i;
}

std::vector<size_t> labelCellCounts(const ColorMap& map) {
  std::vector<size_t> n(256, 0);
  const uint8_t* t = map.data();
  for (size_t i = 0; i < ColorMap::kCells; ++i) ++n[t[i]];
  return n;
}

}  // namespace cp::color
