#include "chromaplan/color/table_pass.hpp"

// The loops index raw pointers, not std::array / std::vector: the fuzz build leaves this
// file out of the sanitizers (tests/fuzz/bulk_loops.ignorelist), and LLVM does not inline an
// instrumented operator[] into an uninstrumented loop, which made every cell a call.
namespace cp::color {

uint8_t maxLabel(const uint8_t* table, size_t n) {
  uint8_t top = 0;
  for (size_t i = 0; i < n; ++i) top = table[i] > top ? table[i] : top;
  return top;
}

bool translateLabels(const uint8_t* in, uint8_t* out, size_t n, const LabelLut& lut, const LabelLut& flagged) {
  const uint8_t* to = lut.data();
  const uint8_t* flag = flagged.data();
  uint8_t any = 0;
  for (size_t i = 0; i < n; ++i) {
    out[i] = to[in[i]];
    any |= flag[in[i]];
  }
  return any != 0;
}

size_t firstFlagged(const uint8_t* table, size_t n, const LabelLut& flagged) {
  const uint8_t* flag = flagged.data();
  size_t i = 0;
  while (i < n && !flag[table[i]]) ++i;
  return i;
}

std::vector<size_t> labelCellCounts(const ColorMap& map) {
  std::vector<size_t> n(256, 0);
  size_t* count = n.data();
  const uint8_t* t = map.data();
  for (size_t i = 0; i < ColorMap::kCells; ++i) ++count[t[i]];
  return n;
}

}  // namespace cp::color
