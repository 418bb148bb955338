// Welford statistics must match a two-pass computation; batch merge must equal
// adding the pixels one by one.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <vector>

#include "chromaplan/color/color_model.hpp"
#include "chromaplan/util/errors.hpp"

using namespace cp::color;

namespace {
std::vector<std::array<double, 3>> samples(int n, uint64_t seed, double offset) {
  cv::RNG rng(seed);
  std::vector<std::array<double, 3>> v(n);
  for (auto& s : v)
    for (int c = 0; c < 3; ++c) s[c] = offset + rng.gaussian(5.0 + c);
  return v;
}
void twoPass(const std::vector<std::array<double, 3>>& v, double mean[3], double var[3]) {
  for (int c = 0; c < 3; ++c) {
    double s = 0;
    for (const auto& p : v) s += p[c];
    mean[c] = s / v.size();
    double q = 0;
    for (const auto& p : v) q += (p[c] - mean[c]) * (p[c] - mean[c]);
    var[c] = q / v.size();
  }
}
}  // namespace

TEST(GaussStats, WelfordMatchesTwoPass) {
  // Large offset: the naive sum-of-squares formula would lose digits here.
  const auto v = samples(20000, 7, 1e6);
  GaussStats s;
  for (const auto& p : v) s.add(p[0], p[1], p[2]);
  double mean[3], var[3];
  twoPass(v, mean, var);
  EXPECT_EQ(s.count(), v.size());
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(s.mean(c), mean[c], 1e-9 * std::abs(mean[c]));
    EXPECT_NEAR(s.variance(c), var[c], 1e-6 * var[c]);
  }
}

TEST(GaussStats, MergeEqualsSequential) {
  const auto a = samples(3000, 1, 100), b = samples(500, 2, 140);
  GaussStats sa, sb, all;
  for (const auto& p : a) {
    sa.add(p[0], p[1], p[2]);
    all.add(p[0], p[1], p[2]);
  }
  for (const auto& p : b) {
    sb.add(p[0], p[1], p[2]);
    all.add(p[0], p[1], p[2]);
  }
  GaussStats merged = sa;
  merged.merge(sb);
  EXPECT_EQ(merged.count(), all.count());
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(merged.mean(c), all.mean(c), 1e-9);
    EXPECT_NEAR(merged.variance(c), all.variance(c), 1e-8);
  }
  GaussStats empty;
  empty.merge(sa);
  EXPECT_EQ(empty.count(), sa.count());
  EXPECT_DOUBLE_EQ(empty.variance(1), sa.variance(1));
  sa.merge(GaussStats());
  EXPECT_EQ(sa.count(), 3000u);
}

TEST(GaussStats, ResetAndFromMoments) {
  GaussStats s;
  s.add(1, 2, 3);
  s.add(3, 2, 1);
  EXPECT_DOUBLE_EQ(s.variance(0), 1.0);
  EXPECT_DOUBLE_EQ(s.variance(1), 0.0);
  s.reset();
  EXPECT_EQ(s.count(), 0u);
  EXPECT_EQ(s.variance(0), 0.0);
  GaussStats m = GaussStats::fromMoments(4, {10, 20, 30}, {1, 4, 9});
  EXPECT_DOUBLE_EQ(m.mean(2), 30);
  EXPECT_DOUBLE_EQ(m.variance(2), 9);
}

TEST(ColorModelSet, LabelsNamesAndLimits) {
  ColorModelSet set;
  EXPECT_EQ(set.add("white", {255, 255, 255}), 1);
  EXPECT_EQ(set.add("green", {0, 160, 0}), 2);
  EXPECT_EQ(set.find("green"), 2);
  EXPECT_EQ(set.find("nope"), 0);
  EXPECT_THROW(set.add("white", {}), cp::InputError);
  EXPECT_THROW(set.add("", {}), cp::InputError);
  for (int i = 3; i <= kMaxColors; ++i) set.add("c" + std::to_string(i), {});
  EXPECT_THROW(set.add("one-too-many", {}), cp::InputError);
  EXPECT_THROW(set.at(0), std::out_of_range);
  EXPECT_FALSE(set.inMap(1));  // no pixels yet
  set.at(1).stats.add(200, 128, 128);
  EXPECT_TRUE(set.inMap(1));
  EXPECT_DOUBLE_EQ(set.variance(1, 0), set.params.varianceFloor);
  EXPECT_DOUBLE_EQ(set.mahalanobis2(1, 203, 128, 128), 9.0 / set.params.varianceFloor);
}
