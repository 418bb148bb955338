#include "chromaplan/util/crc32.hpp"

#include <cstring>

namespace cp {

namespace {
// Slicing-by-8 (Kounavis & Berry): table k holds the CRC of a byte followed by k zero
// bytes, so eight bytes are folded per step instead of one. A .cpmap is 2 MiB and is
// checked on every load and save, and the fuzz targets check one per input.
// A plain array, not std::array: the fuzz build leaves this file
// out of the sanitizers (tests/fuzz/bulk_loops.ignorelist), and LLVM does not inline an instrumented
// operator[] into an uninstrumented loop.
struct Tables {
  uint32_t t[8][256];
};

Tables makeTables() {
  Tables tables{};
  auto& t = tables.t;
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[0][i] = c;
  }
  for (uint32_t i = 0; i < 256; ++i)
    for (size_t k = 1; k < 8; ++k) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFu];
  return tables;
}

}  // namespace

uint32_t crc32(const void* data, size_t size, uint32_t crc) {
  static const Tables tables = makeTables();
  const auto& t = tables.t;
  const auto* p = static_cast<const uint8_t*>(data);
  crc = ~crc;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  // One unaligned 8-byte load per step (memcpy compiles to a single mov).
  for (; size >= 8; p += 8, size -= 8) {
    uint64_t w;
    std::memcpy(&w, p, 8);
    w ^= crc;
    crc = t[7][w & 0xFFu] ^ t[6][(w >> 8) & 0xFFu] ^ t[5][(w >> 16) & 0xFFu] ^ t[4][(w >> 24) & 0xFFu] ^
          t[3][(w >> 32) & 0xFFu] ^ t[2][(w >> 40) & 0xFFu] ^ t[1][(w >> 48) & 0xFFu] ^ t[0][w >> 56];
  }
#endif
  for (; size > 0; ++p, --size) crc = t[0][(crc ^ *p) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

}  // namespace cp
