// The peer classifiers of the real-photo benchmark, on synthetic samples whose
// right answer is known: they must be correct yardsticks before their figures
// are quoted beside chromaplan's.
#include <gtest/gtest.h>

#include <random>

#include "chromaplan/eval/photo_peers.hpp"

namespace {

using cp::LabelledSamples;
using cp::color::ColorMap;

// Two classes with means 40 apart in Y (sd 6 per channel); class 1 has `n1` samples, class 2 `n2`.
LabelledSamples twoBlobs(int n1, int n2, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 6);
  LabelledSamples s;
  s.classes = 2;
  auto add = [&](int label, double y, int n) {
    for (int i = 0; i < n; ++i) {
      for (double mean : {y, 128.0, 128.0})
        s.ycbcr.push_back(static_cast<uint8_t>(std::clamp(std::lround(mean + noise(rng)), 0L, 255L)));
      s.label.push_back(static_cast<cp::color::Label>(label));
    }
  };
  add(1, 100, n1);
  add(2, 140, n2);
  return s;
}

using Builder = void (*)(const LabelledSamples&, ColorMap&);

void expectSeparates(Builder build) {
  ColorMap map;
  build(twoBlobs(20000, 20000, 1), map);
  EXPECT_EQ(map.lookup(100, 128, 128), 1);
  EXPECT_EQ(map.lookup(140, 128, 128), 2);
  EXPECT_EQ(map.lookup(90, 126, 130), 1);
  EXPECT_EQ(map.lookup(150, 130, 126), 2);
}

TEST(PhotoPeers, EveryPeerSeparatesTwoBlobs) {
  expectSeparates(cp::buildNaiveBayesMap);
  expectSeparates(cp::buildQdaMap);
  expectSeparates(cp::buildOpenCvNormalBayesMap);
  expectSeparates(cp::buildHistogramMap);
}

TEST(PhotoPeers, PriorsMoveTheBoundaryTowardsTheRarerClass) {
  // At Y = 122 (past the midpoint 120) equal priors say class 2; a 50:1 prior for class 1 moves the
  // boundary by sd^2 ln(50) / 40 = 3.5 to 123.5, so it says class 1.
  ColorMap equal, skewed;
  cp::buildNaiveBayesMap(twoBlobs(20000, 20000, 2), equal);
  cp::buildNaiveBayesMap(twoBlobs(50000, 1000, 2), skewed);
  EXPECT_EQ(equal.lookup(122, 128, 128), 2);
  EXPECT_EQ(skewed.lookup(122, 128, 128), 1);
  ColorMap qda;
  cp::buildQdaMap(twoBlobs(50000, 1000, 2), qda);
  EXPECT_EQ(qda.lookup(122, 128, 128), 1);
  // OpenCV's classifier has no priors: the skewed counts do not move its boundary.
  ColorMap nb;
  cp::buildOpenCvNormalBayesMap(twoBlobs(50000, 1000, 2), nb);
  EXPECT_EQ(nb.lookup(122, 128, 128), 2);
}

TEST(PhotoPeers, HistogramLeavesColorsFarFromEverySampleUnknown) {
  ColorMap map;
  cp::buildHistogramMap(twoBlobs(20000, 20000, 3), map);
  EXPECT_EQ(map.lookup(250, 20, 230), 0);
  EXPECT_EQ(map.lookup(10, 128, 128), 0);
}

}  // namespace
