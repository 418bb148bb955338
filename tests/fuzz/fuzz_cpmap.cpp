// libFuzzer target: chromaplan .cpmap files (cp::color::decodeCpmap).
//
// Each input is decoded twice:
//  - as it is (reaches the size, magic and checksum checks);
//  - as "header + run-length table": the bytes before the header's table offset
//    (u32 at byte 32) are the header and color records, the rest is the table
//    run-length encoded (fuzz_common.hpp); the target appends the 2 MiB table and a
//    correct CRC-32 so mutations get past the checksum.
// Oracle: a decoded map encodes, and the encoding decodes again.
#include <cstring>
#include <vector>

#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/util/byte_io.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"
#include "fuzz_common.hpp"

namespace {

// The 2 MiB blocks are reused across inputs: ASan maps every block over 128 KiB
// afresh, and fresh blocks cost more than the parse (docs/fuzzing.md, "Speed").
void decodeAndCheck(const std::vector<uint8_t>& bytes) {
  using namespace cp::color;
  static MapBundle b, again;
  static std::vector<uint8_t> encoded;
  try {
    decodeCpmap(bytes, "fuzz.cpmap", b);
  } catch (const cp::InputError&) {
    return;
  }
  try {
    encodeCpmap(b, encoded);
    decodeCpmap(encoded, "re-encoded", again);
  } catch (const cp::InputError& e) {
    cp::fuzz::oracleFailed("a decoded .cpmap does not survive encode -> decode", e);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  cp::fuzz::keepLargeBlocksOnTheHeap();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using cp::color::ColorMap;
  decodeAndCheck(std::vector<uint8_t>(data, data + size));
  if (size < 40) return 0;
  uint32_t tableOffset = 0;
  for (int i = 0; i < 4; ++i) tableOffset |= static_cast<uint32_t>(data[32 + i]) << (8 * i);
  const size_t head = tableOffset < size ? tableOffset : size;
  static std::vector<uint8_t> table;
  cp::fuzz::expandTable(data + head, size - head, table, ColorMap::kCells);
  static std::vector<uint8_t> file;
  file.assign(data, data + head);
  file.insert(file.end(), table.begin(), table.end());
  cp::appendU32(file, cp::crc32(file.data(), file.size()));
  decodeAndCheck(file);
  return 0;
}
