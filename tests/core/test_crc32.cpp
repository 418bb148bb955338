// CRC-32 (util/crc32): the slicing-by-8 implementation against the check value of the
// standard and against the one-byte-at-a-time definition, at every length and alignment
// that exercises its 8-byte loop and its tail.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "chromaplan/util/crc32.hpp"

namespace {

// The definition: reflected, polynomial 0xEDB88320, one bit at a time.
uint32_t crc32Bitwise(const uint8_t* p, size_t n, uint32_t crc = 0) {
  crc = ~crc;
  for (size_t i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int k = 0; k < 8; ++k) crc = (crc & 1) ? 0xEDB88320u ^ (crc >> 1) : crc >> 1;
  }
  return ~crc;
}

TEST(Crc32, CheckValueOfTheStandard) {
  const std::string s = "123456789";
  EXPECT_EQ(cp::crc32(s.data(), s.size()), 0xCBF43926u);
  EXPECT_EQ(cp::crc32(s.data(), 0), 0u);
}

TEST(Crc32, EqualsTheBitwiseDefinitionAtEveryLengthAndAlignment) {
  std::mt19937 rng(20261216);
  std::vector<uint8_t> buf(300);
  for (auto& b : buf) b = static_cast<uint8_t>(rng());
  for (size_t offset = 0; offset < 8; ++offset)
    for (size_t n = 0; n + offset <= 200; ++n)
      ASSERT_EQ(cp::crc32(buf.data() + offset, n), crc32Bitwise(buf.data() + offset, n))
          << "offset " << offset << ", length " << n;
}

TEST(Crc32, ContinuesARunningChecksum) {
  std::vector<uint8_t> buf(1 << 16);
  std::mt19937 rng(7);
  for (auto& b : buf) b = static_cast<uint8_t>(rng());
  const uint32_t whole = cp::crc32(buf.data(), buf.size());
  EXPECT_EQ(whole, crc32Bitwise(buf.data(), buf.size()));
  for (size_t split : {size_t{1}, size_t{7}, size_t{8}, size_t{4099}})
    EXPECT_EQ(cp::crc32(buf.data() + split, buf.size() - split, cp::crc32(buf.data(), split)), whole) << split;
}

}  // namespace
