// LearnGaussParams: the default "far from other known colors" threshold must
// reject a known neighbour's pixels inside the candidate region while keeping
// the target's; too small or too large thresholds must do worse. Also Valid()
// and RemoveFromMap.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "chromaplan/color/learn.hpp"
#include "chromaplan/color/synthetic.hpp"

using namespace cp::color;

namespace {

// Neighbour N is known; target T is being learnt. T's mean lies ~9 of N's
// sigmas from N - the situation of a white line region that also catches field.
ColorModelSet neighbourSet() {
  ColorModelSet s;
  const Label n = s.add("field", {0, 160, 0});
  s.at(n).stats = GaussStats::fromMoments(5000, {120, 110, 120}, {36, 16, 16});
  s.add("line", {255, 255, 255});
  return s;
}
constexpr double kTargetMean[3] = {170, 120, 132};
constexpr double kTargetSigma[3] = {8, 4, 4};

struct Scene {
  cv::Mat img, isTarget, isNeighbour, mask;
};

// 120x100 candidate region: top 80% target pixels, bottom 20% neighbour pixels.
Scene makeScene(uint64_t seed) {
  ColorModelSet s = neighbourSet();
  cv::RNG rng(seed);
  Scene sc;
  sc.img.create(100, 120, CV_8UC3);
  sc.isTarget = cv::Mat::zeros(100, 120, CV_8UC1);
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 120; ++x) {
      if (y < 80) {
        cv::Vec3b p;
        for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<uint8_t>(kTargetMean[c] + rng.gaussian(kTargetSigma[c]));
        sc.img.at<cv::Vec3b>(y, x) = p;
        sc.isTarget.at<uint8_t>(y, x) = 255;
      } else {
        sc.img.at<cv::Vec3b>(y, x) = samplePixel(s, 1, rng);
      }
    }
  sc.isNeighbour = 255 - sc.isTarget;
  sc.mask = cv::Mat(100, 120, CV_8UC1, cv::Scalar(255));
  return sc;
}

struct Outcome {
  double retention, contamination, meanError;
};

Outcome learnWith(double threshold, const Scene& sc) {
  LearnOptions o;
  o.otherColorDistance = threshold;
  o.mode = LearnOptions::Mode::kReplace;
  ColorModelSet s = neighbourSet();
  const LearnResult t = learnGaussParams(s, 2, sc.img, sc.isTarget, o);
  const LearnResult n = learnGaussParams(s, 2, sc.img, sc.isNeighbour, o);
  const LearnResult all = learnGaussParams(s, 2, sc.img, sc.mask, o);
  EXPECT_EQ(all.candidate, t.candidate + n.candidate);
  EXPECT_EQ(all.accepted, t.accepted + n.accepted);
  double err = 0;
  for (int c = 0; c < 3; ++c) err += std::pow(s.at(2).stats.mean(c) - kTargetMean[c], 2);
  return {static_cast<double>(t.accepted) / t.candidate, static_cast<double>(n.accepted) / n.candidate,
          all.accepted ? std::sqrt(err) : 1e9};
}

}  // namespace

TEST(LearnGaussParams, DefaultThresholdRejectsKnownNeighbourKeepsTarget) {
  const Scene sc = makeScene(5);
  const double def = LearnOptions{}.otherColorDistance;
  const Outcome d = learnWith(def, sc), small = learnWith(1.0, sc), large = learnWith(12.0, sc);
  EXPECT_GE(d.retention, 0.97);
  EXPECT_LE(d.contamination, 0.02);
  EXPECT_LT(d.meanError, 1.0);
  // Too small: most neighbour pixels leak in and drag the mean towards the field.
  EXPECT_GE(small.contamination, 0.5);
  EXPECT_GT(small.meanError, 3 * d.meanError);
  // Too large: the target itself is mostly refused and what is kept is biased.
  EXPECT_LE(large.retention, 0.5);
  EXPECT_GT(large.meanError, 3 * d.meanError);
}

TEST(LearnGaussParams, CountsAndAccumulate) {
  const Scene sc = makeScene(6);
  ColorModelSet s = neighbourSet();
  const LearnResult r1 = learnGaussParams(s, 2, sc.img, sc.isTarget);
  EXPECT_EQ(r1.candidate, 80 * 120);
  EXPECT_EQ(s.at(2).stats.count(), static_cast<uint64_t>(r1.accepted));
  const LearnResult r2 = learnGaussParams(s, 2, sc.img, sc.isTarget);
  EXPECT_EQ(s.at(2).stats.count(), static_cast<uint64_t>(r1.accepted + r2.accepted));
  // The first learnt color has no known neighbours: everything is accepted.
  ColorModelSet fresh;
  fresh.add("only", {});
  const LearnResult r3 = learnGaussParams(fresh, 1, sc.img, sc.mask);
  EXPECT_EQ(r3.accepted, r3.candidate);
  EXPECT_THROW(learnGaussParams(s, 2, sc.img, cv::Mat(3, 3, CV_8UC1)), std::invalid_argument);
}

TEST(Valid, CorrectlyLearntColorIsValidWrongOneIsRemoved) {
  ColorModelSet truthSet = soccerModelSet();
  cv::Mat truth;
  const cv::Mat frame1 = syntheticScene(truthSet, {160, 120}, 21, &truth);
  const cv::Mat frame2 = syntheticScene(truthSet, {160, 120}, 22, &truth);
  // The region we expect to be white in the later frame.
  cv::Mat white2 = truth == 2, pink2 = truth == 4;
  ASSERT_GT(cv::countNonZero(white2), 100);

  ColorModelSet s;
  for (size_t k = 1; k <= truthSet.size(); ++k) s.add(truthSet.at(static_cast<Label>(k)).name, {});
  cv::Mat truth1;
  syntheticScene(truthSet, {160, 120}, 21, &truth1);
  learnGaussParams(s, 1, frame1, truth1 == 1);
  learnGaussParams(s, 2, frame1, truth1 == 2);
  // "Pink" learnt from a region that was really orange: a failed region match.
  learnGaussParams(s, 4, frame1, truth1 == 3);
  ColorMap map;
  buildColorMap(s, map);
  const double fw = labelledFraction(map, frame2, white2, 2);
  EXPECT_GE(fw, kDefaultValidFraction);
  EXPECT_TRUE(isValid(map, frame2, white2, 2));
  EXPECT_FALSE(isValid(map, frame2, white2, 2, std::nextafter(fw, 2.0)));
  EXPECT_LT(labelledFraction(map, frame2, pink2, 4), 0.1);
  EXPECT_FALSE(isValid(map, frame2, pink2, 4));
  removeFromMap(s, 4, map);
  EXPECT_FALSE(s.at(4).enabled);
  EXPECT_FALSE(s.at(4).valid);
  for (size_t i = 0; i < ColorMap::kCells; ++i) ASSERT_NE(map.data()[i], 4);
  EXPECT_TRUE(isValid(map, frame2, white2, 2));  // the others survive the rebuild
}

namespace {
// Pixels of one surface (mean m, sd 2.5 per channel) under light of relative intensity s:
// Y and the chroma offsets from 128 scale by s.
cv::Mat litSurface(const double m[3], double s, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat img(60, 60, CV_8UC3);
  const double black[3] = {0, 128, 128};
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      for (int c = 0; c < 3; ++c)
        img.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uint8_t>(black[c] + s * (m[c] - black[c]) + rng.gaussian(2.5));
  return img;
}
}  // namespace

TEST(IntensitySpread, RayAndDistanceFollowTheLightsIntensity) {
  ColorModelSet set;
  set.add("pink", {});
  set.at(1).stats = GaussStats::fromMoments(100, {120, 100, 190}, {9, 4, 4});
  set.params.intensitySpread = 0.2;
  const std::array<double, 3> v = set.intensityRay(1);
  EXPECT_DOUBLE_EQ(v[0], 24.0);  // 0.2 * (120 - 0)
  EXPECT_DOUBLE_EQ(v[1], -5.6);  // 0.2 * (100 - 128)
  EXPECT_DOUBLE_EQ(v[2], 12.4);  // 0.2 * (190 - 128)
  EXPECT_DOUBLE_EQ(set.marginalVariance(1, 0), 9 + 24.0 * 24.0);
  // Along the ray (the same surface 20% brighter: mean + v) the distance is that of one
  // sd of the light; across it (the same offset with the chroma shift reversed) it is huge.
  EXPECT_NEAR(
      set.mahalanobis2(1, 144, 94.4, 202.4),
      1.0 / (1 + 24.0 * 24 / 9 + 5.6 * 5.6 / 4 + 12.4 * 12.4 / 4) * (24.0 * 24 / 9 + 5.6 * 5.6 / 4 + 12.4 * 12.4 / 4),
      1e-9);
  EXPECT_LT(set.mahalanobis2(1, 144, 94.4, 202.4), 1.0);
  EXPECT_GT(set.mahalanobis2(1, 144, 105.6, 177.6), 50.0);
  // Limited range: black is Y 16. Without the spread the distance is the diagonal one.
  set.convention = cp::color::YcbcrConvention::kBt601Limited;
  EXPECT_DOUBLE_EQ(set.intensityRay(1)[0], 0.2 * (120 - 16));
  set.params.intensitySpread = 0;
  EXPECT_DOUBLE_EQ(set.mahalanobis2(1, 123, 102, 190), 1.0 + 1.0);
  EXPECT_DOUBLE_EQ(set.intensityRay(1)[2], 0.0);
}

TEST(IntensitySpread, LabelsTheSurfaceUnderDimmerAndBrighterLightOnly) {
  // A saturated pink learnt from one view; the same surface 25% dimmer or 20% brighter
  // falls outside the single-view Gaussian but inside the one with the intensity ray,
  // while a grey as bright as the dimmer pink (what the diagonal widening would take) stays out.
  const double pink[3] = {140, 105, 185}, grey[3] = {105, 122, 150};
  const cv::Mat learnt = litSurface(pink, 1.0, 1), all(60, 60, CV_8UC1, cv::Scalar(255));
  auto fractionLabelled = [&](double spread, const double* m, double s) {
    ColorModelSet set;
    set.add("pink", {255, 105, 180});
    set.params.intensitySpread = spread;
    learnGaussParams(set, 1, learnt, all);
    ColorMap map;
    buildColorMap(set, map);
    return labelledFraction(map, litSurface(m, s, 7), all, 1);
  };
  for (double s : {0.75, 1.2}) {
    EXPECT_LT(fractionLabelled(0, pink, s), 0.05) << s;
    EXPECT_GT(fractionLabelled(0.15, pink, s), 0.9) << s;
  }
  EXPECT_GT(fractionLabelled(0.15, pink, 1.0), 0.99);  // the learning view itself
  EXPECT_LT(fractionLabelled(0.15, grey, 1.0), 0.05);
}
