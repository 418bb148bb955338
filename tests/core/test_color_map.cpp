// The fast color-map build must equal straightforward per-cell evaluation of
// Eq. 2 over all 2,097,152 cells, for several random model sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/synthetic.hpp"

using namespace cp::color;

namespace {

struct Comparison {
  size_t mismatches = 0;         // differ although the reference margin is clear
  size_t nearTies = 0;           // cells whose top-two log-likelihoods differ by < eps
  size_t nearTieMismatches = 0;  // of those, how many differ (allowed)
  size_t labelled = 0;           // non-zero cells (guards against trivially empty maps)
};

constexpr double kTieEps = 1e-9;  // nats; rounding noise is ~1e-14

Comparison compareAllCells(const ColorModelSet& set) {
  ColorMap fast;
  buildColorMap(set, fast);
  ReferenceEvaluator ref(set);
  Comparison c;
  for (int iy = 0; iy < 128; ++iy)
    for (int icb = 0; icb < 128; ++icb)
      for (int icr = 0; icr < 128; ++icr) {
        double margin = 0;
        const Label want = ref.label(iy, icb, icr, &margin);
        const Label got = fast.cell(iy, icb, icr);
        c.labelled += got != 0;
        if (margin < kTieEps) {
          ++c.nearTies;
          c.nearTieMismatches += got != want;
        } else if (got != want) {
          ++c.mismatches;
        }
      }
  return c;
}

}  // namespace

TEST(ColorMap, IndexFormula) {
  EXPECT_EQ(ColorMap::index(0, 0, 0), 0u);
  EXPECT_EQ(ColorMap::index(255, 255, 255), ColorMap::kCells - 1);
  EXPECT_EQ(ColorMap::index(3, 5, 7), (1u << 14) | (2u << 7) | 3u);
  EXPECT_EQ(ColorMap::index(200, 17, 90), ColorMap::cellIndex(100, 8, 45));
}

// The table's storage is calloc'd and not zeroed again (color_map.hpp): a new map is all
// unknown even where freed maps full of labels were, and copies carry every cell.
TEST(ColorMap, NewMapIsAllUnknownWhereFreedLabelledMapsWere) {
  for (int round = 0; round < 4; ++round) {
    {
      std::vector<ColorMap> used(3);
      for (ColorMap& m : used) std::fill(m.data(), m.data() + ColorMap::kCells, uint8_t{7});
    }
    std::vector<ColorMap> fresh(3);
    for (const ColorMap& m : fresh)
      EXPECT_EQ(std::count(m.data(), m.data() + ColorMap::kCells, uint8_t{0}),
                static_cast<std::ptrdiff_t>(ColorMap::kCells));
    fresh[0].cell(1, 2, 3) = 5;
    fresh[0].cell(127, 127, 127) = 9;
    const ColorMap copy = fresh[0];
    EXPECT_EQ(copy, fresh[0]);
    EXPECT_EQ(copy.cell(127, 127, 127), 9);
    EXPECT_NE(copy, fresh[1]);
    fresh[1] = copy;
    EXPECT_EQ(fresh[1], fresh[0]);
  }
}

// clear() zeros only the rows row() wrote, unless cell() or data() gave write access
// (color_map.hpp): a map rebuilt in place must equal a fresh build whatever it held before.
TEST(ColorMap, RebuildInPlaceEqualsFreshBuild) {
  const ColorModelSet a = randomModelSet(5, 31), b = randomModelSet(3, 32);
  ColorMap freshB;
  buildColorMap(b, freshB);
  ColorMap m;
  buildColorMap(a, m);
  ASSERT_NE(m, freshB);
  buildColorMap(b, m);  // a's rows that b leaves alone must be zero again
  EXPECT_EQ(m, freshB);
  ASSERT_EQ(freshB.cell(0, 0, 0), 0);  // a row far from every color: b writes nothing there
  m.cell(0, 0, 0) = 3;
  buildColorMap(b, m);
  EXPECT_EQ(m, freshB);
  std::fill(m.data(), m.data() + ColorMap::kCells, uint8_t{9});
  buildColorMap(b, m);
  EXPECT_EQ(m, freshB);
  // A copy carries what was written: clearing it clears those rows too.
  m.row(0, 1)[2] = 4;
  ColorMap copy = m;
  copy.clear();
  EXPECT_EQ(std::count(copy.data(), copy.data() + ColorMap::kCells, uint8_t{0}),
            static_cast<std::ptrdiff_t>(ColorMap::kCells));
}

TEST(ColorMap, EqualsReferenceOverAllCellsForRandomSets) {
  const struct {
    int n;
    uint32_t seed;
  } cases[] = {{5, 1}, {5, 2}, {1, 3}, {8, 4}, {31, 5}};
  for (const auto& tc : cases) {
    ColorModelSet set = randomModelSet(tc.n, tc.seed);
    const Comparison c = compareAllCells(set);
    SCOPED_TRACE("n=" + std::to_string(tc.n) + " seed=" + std::to_string(tc.seed));
    EXPECT_EQ(c.mismatches, 0u);
    EXPECT_GT(c.labelled, 1000u);
    // Near-ties are measure-zero in theory; more than a handful means the fast
    // path computes a different quantity.
    EXPECT_LE(c.nearTies, 16u);
    RecordProperty("near_ties_" + std::to_string(tc.seed), static_cast<int>(c.nearTies));
  }
}

TEST(ColorMap, EqualsReferenceWithBoundDisabledAndWideFloor) {
  ColorModelSet set = randomModelSet(5, 11);
  set.params.unknownBound = 0;  // disabled: every cell gets the MAP color
  set.params.varianceFloor = 30;
  const Comparison c = compareAllCells(set);
  EXPECT_EQ(c.mismatches, 0u);
  EXPECT_EQ(c.labelled, ColorMap::kCells);
  EXPECT_LE(c.nearTies, 64u);
}

TEST(ColorMap, EqualsReferenceWithIntensityRay) {
  // Covariance D + v v^T: the rank-one term's Sherman-Morrison distance and determinant.
  for (uint32_t seed : {21u, 22u}) {
    ColorModelSet set = randomModelSet(6, seed);
    set.params.intensitySpread = 0.15;
    const Comparison c = compareAllCells(set);
    SCOPED_TRACE("seed=" + std::to_string(seed));
    EXPECT_EQ(c.mismatches, 0u);
    EXPECT_GT(c.labelled, 1000u);
    EXPECT_LE(c.nearTies, 16u);
    // The ray changes the map: it is not the diagonal model.
    ColorModelSet diag = set;
    diag.params.intensitySpread = 0;
    ColorMap a, b;
    buildColorMap(set, a);
    buildColorMap(diag, b);
    EXPECT_NE(a, b);
  }
}

TEST(ColorMap, SoccerSetEqualsReference) {
  const Comparison c = compareAllCells(soccerModelSet());
  EXPECT_EQ(c.mismatches, 0u);
  EXPECT_EQ(c.nearTieMismatches, 0u);
}

TEST(ColorMap, ExactTieGoesToLowestLabel) {
  ColorModelSet set;
  for (const char* n : {"a", "b"}) {
    const Label l = set.add(n, {});
    set.at(l).stats = GaussStats::fromMoments(10, {100, 100, 100}, {25, 25, 25});
  }
  ColorMap map;
  buildColorMap(set, map);
  ReferenceEvaluator ref(set);
  size_t ones = 0, twos = 0;
  for (size_t i = 0; i < ColorMap::kCells; ++i) {
    ones += map.data()[i] == 1;
    twos += map.data()[i] == 2;
  }
  EXPECT_GT(ones, 0u);
  EXPECT_EQ(twos, 0u);
  EXPECT_EQ(ref.label(50, 50, 50), 1);
}

TEST(ColorMap, UnknownBoundKeepsBackgroundUnknown) {
  ColorModelSet set;
  const Label l = set.add("orange", {});
  set.at(l).stats = GaussStats::fromMoments(100, {140, 80, 200}, {16, 16, 16});  // sigma 4
  ColorMap map;
  buildColorMap(set, map);
  EXPECT_EQ(map.lookup(140, 80, 200), l);
  // 3 sigma along one axis is inside a 3.5 sigma bound, 4 sigma is outside.
  EXPECT_EQ(map.lookup(152, 80, 200), l);
  EXPECT_EQ(map.lookup(158, 80, 200), 0);
  // Inside the per-axis box but outside the ellipsoid: 2.5 sigma on every axis (d = 4.3).
  EXPECT_EQ(map.lookup(150, 70, 210), 0);
  EXPECT_EQ(map.lookup(20, 128, 128), 0);
  set.params.unknownBound = 5.0;
  buildColorMap(set, map);
  EXPECT_EQ(map.lookup(158, 80, 200), l);
  set.params.unknownBound = 0;  // disabled
  buildColorMap(set, map);
  EXPECT_EQ(map.lookup(20, 128, 128), l);
}

TEST(ColorMap, DisabledAndEmptyColorsAreNotMapped) {
  ColorModelSet set = soccerModelSet();
  ColorMap map;
  buildColorMap(set, map);
  EXPECT_EQ(map.lookup(215, 128, 128), 2);
  set.at(2).enabled = false;
  buildColorMap(set, map);
  for (size_t i = 0; i < ColorMap::kCells; ++i) ASSERT_NE(map.data()[i], 2);
  set.at(2).enabled = true;
  set.at(2).stats.reset();
  buildColorMap(set, map);
  EXPECT_NE(map.lookup(215, 128, 128), 2);
  ColorModelSet empty;
  buildColorMap(empty, map);
  for (size_t i = 0; i < ColorMap::kCells; ++i) ASSERT_EQ(map.data()[i], 0);
}

TEST(ColorMap, VarianceFloorPreventsDegenerateColor) {
  ColorModelSet set;
  const Label l = set.add("flat", {});
  for (int i = 0; i < 50; ++i) set.at(l).stats.add(100, 120, 140);  // zero variance
  ColorMap map;
  buildColorMap(set, map);
  // sigma floor 1.5 at bound 3.5 reaches +-5 code values.
  EXPECT_EQ(map.lookup(100, 120, 140), l);
  EXPECT_EQ(map.lookup(104, 120, 140), l);
  EXPECT_EQ(map.lookup(100, 116, 140), l);
  EXPECT_EQ(map.lookup(110, 120, 140), 0);
}
