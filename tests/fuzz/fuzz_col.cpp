// libFuzzer target: UT Austin Villa .col tables (cp::color::decodeCol).
//
// Input: u8 N, then N color names as (u8 length, bytes) for decodeCol's `names`
// (N = 0: the default UT names), then the table run-length encoded (fuzz_common.hpp).
// Oracle: with the default names, encodeCol gives back the decoded table byte for byte.
#include <string>
#include <vector>

#include "chromaplan/color/col_io.hpp"
#include "chromaplan/util/errors.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  cp::fuzz::keepLargeBlocksOnTheHeap();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace cp::color;
  if (size == 0) return 0;
  size_t pos = 1;
  std::vector<std::string> names;
  for (int k = 0; k < data[0]; ++k) {
    if (pos >= size) return 0;
    const size_t len = data[pos++];
    if (len > size - pos) return 0;
    names.emplace_back(reinterpret_cast<const char*>(data + pos), len);
    pos += len;
  }
  static std::vector<uint8_t> table;
  cp::fuzz::expandTable(data + pos, size - pos, table, ColorMap::kCells);
  // Reused across inputs: ASan maps every block over 128 KiB afresh, and three fresh
  // 2 MiB blocks per input cost more than the parse (docs/fuzzing.md, "Speed").
  static MapBundle b;
  static std::vector<uint8_t> encoded;
  try {
    decodeCol(table, "fuzz.col", names, b);
  } catch (const cp::InputError&) {
    return 0;
  }
  if (names.empty()) {
    encodeCol(b, ColUnmapped::kError, nullptr, encoded);
    if (encoded != table) cp::fuzz::oracleFailed("decodeCol -> encodeCol changed the table");
  }
  return 0;
}
