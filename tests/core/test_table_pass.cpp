// The table passes (color/table_pass) against straightforward per-cell loops, on
// short tables of every length up to 300 (so a vectorised body and its tail both run)
// and on a whole 128^3 map. The fuzz build leaves table_pass.cpp uninstrumented; this
// test is where ASan and UBSan see it (the `asan` preset runs the core label).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "chromaplan/color/table_pass.hpp"

using namespace cp::color;

namespace {

std::vector<uint8_t> randomTable(size_t n, uint32_t seed, int top) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> label(0, top);
  std::vector<uint8_t> t(n);
  for (auto& v : t) v = static_cast<uint8_t>(label(rng));
  return t;
}

}  // namespace

TEST(TablePass, MaxLabelTranslateAndFirstFlaggedMatchPerCellLoops) {
  LabelLut lut{}, flagged{};
  for (size_t v = 0; v < 256; ++v) lut[v] = static_cast<uint8_t>(255 - v);
  flagged[7] = 1;
  for (size_t n = 0; n <= 300; ++n) {
    const std::vector<uint8_t> in = randomTable(n, static_cast<uint32_t>(n) + 1, 8);
    uint8_t top = 0;
    size_t first = n;
    for (size_t i = 0; i < n; ++i) {
      top = in[i] > top ? in[i] : top;
      if (first == n && in[i] == 7) first = i;
    }
    EXPECT_EQ(maxLabel(in.data(), n), top) << n;
    std::vector<uint8_t> out(n, 0);
    EXPECT_EQ(translateLabels(in.data(), out.data(), n, lut, flagged), first < n) << n;
    for (size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], 255 - in[i]) << n << " " << i;
    EXPECT_EQ(firstFlagged(in.data(), n, flagged), first) << n;
  }
}

TEST(TablePass, CellCountsOfAWholeMap) {
  ColorMap map;
  const std::vector<uint8_t> labels = randomTable(ColorMap::kCells, 42, 30);
  std::copy(labels.begin(), labels.end(), map.data());
  map.data()[ColorMap::kCells - 1] = 255;  // the last cell and the top label
  std::vector<size_t> expected(256, 0);
  for (size_t i = 0; i < ColorMap::kCells; ++i) ++expected[map.data()[i]];
  const std::vector<size_t> counts = labelCellCounts(map);
  EXPECT_EQ(counts, expected);
  EXPECT_EQ(counts[255], 1u);
  EXPECT_EQ(maxLabel(map.data(), ColorMap::kCells), 255);
}
