// Learning from labelled pixels: density models, the held-out choice of kind,
// priors, negative samples, and how the unknown bound behaves.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chromaplan/color/labelled_learning.hpp"
#include "chromaplan/util/errors.hpp"

namespace {

using namespace cp::color;

// n pixels from N(mean, sd^2) per channel, rounded and clamped to 0..255.
void addGaussian(SampleCollector& c, std::mt19937& rng, std::array<double, 3> mean, std::array<double, 3> sd, int n) {
  std::normal_distribution<double> z(0, 1);
  for (int i = 0; i < n; ++i) {
    uint8_t v[3];
    for (int ch = 0; ch < 3; ++ch)
      v[ch] = static_cast<uint8_t>(std::clamp(std::lround(mean[ch] + sd[ch] * z(rng)), 0L, 255L));
    c.add(v[0], v[1], v[2]);
  }
}

// A color's pixels spread evenly over the folds, as five images would be.
void addSplit(FoldedSamples& s, std::mt19937& rng, std::array<double, 3> mean, std::array<double, 3> sd, int n) {
  for (int f = 0; f < kFolds; ++f) addGaussian(s.fold[f], rng, mean, sd, n / kFolds);
}

LabelledInput twoColors() {
  LabelledInput in;
  in.colors = {"green", "white"};
  in.display = {{0, 255, 0}, {255, 255, 255}};
  in.samples.resize(3);
  return in;
}

// Integral of p over the cube: the sum at every 128^3 cell centre times the cell volume.
double integral(const DensityModel& m) {
  double sum = 0;
  for (int y = 0; y < 128; ++y)
    for (int cb = 0; cb < 128; ++cb)
      for (int cr = 0; cr < 128; ++cr)
        sum += std::exp(m.logDensity(ColorMap::cellCentre(y), ColorMap::cellCentre(cb), ColorMap::cellCentre(cr)));
  return sum * 8;
}

TEST(DensityModel, EveryKindIsADensityOverTheCube) {
  std::mt19937 rng(424242);
  SampleCollector c;
  addGaussian(c, rng, {120, 100, 110}, {12, 5, 7}, 20000);
  addGaussian(c, rng, {180, 130, 125}, {6, 3, 3}, 10000);
  const WeightedSamples s = c.samples();
  for (ModelKind k : {ModelKind::kIndependent, ModelKind::kFull, ModelKind::kMixture, ModelKind::kHistogram}) {
    const DensityModel m = DensityModel::fit(k, s);
    EXPECT_NEAR(integral(m), 1.0, 0.03) << modelKindName(k);
  }
}

TEST(DensityModel, TooFewPixelsForAKindIsAnInputError) {
  std::mt19937 rng(5);
  SampleCollector c;
  addGaussian(c, rng, {100, 100, 100}, {5, 5, 5}, 100);
  EXPECT_NO_THROW(DensityModel::fit(ModelKind::kFull, c.samples()));
  EXPECT_THROW(DensityModel::fit(ModelKind::kHistogram, c.samples()), cp::InputError);
  EXPECT_THROW(parseModelKind("gmm"), cp::InputError);
}

TEST(DensityModel, MixtureSeparatesTwoClustersThatOneGaussianBlurs) {
  std::mt19937 rng(7);
  SampleCollector c;
  addGaussian(c, rng, {90, 110, 100}, {5, 3, 3}, 5000);
  addGaussian(c, rng, {170, 110, 100}, {5, 3, 3}, 5000);
  const WeightedSamples s = c.samples();
  FitOptions two;
  two.mixtureComponents = 2;
  const DensityModel mix = DensityModel::fit(ModelKind::kMixture, s, two);
  const DensityModel one = DensityModel::fit(ModelKind::kFull, s);
  EXPECT_EQ(mix.components(), 2);
  // Between the clusters the mixture is far less dense than at either centre.
  EXPECT_LT(mix.logDensity(130, 110, 100), mix.logDensity(90, 110, 100) - 10);
  EXPECT_GT(mix.meanLogLikelihood(s), one.meanLogLikelihood(s) + 0.5);
}

TEST(LabelledLearning, HeldOutLikelihoodPicksAFlexibleKindForABimodalColor) {
  std::mt19937 rng(11);
  LabelledInput in = twoColors();
  addSplit(in.samples[1], rng, {80, 100, 100}, {4, 3, 3}, 6000);
  addSplit(in.samples[1], rng, {160, 100, 100}, {4, 3, 3}, 6000);
  addSplit(in.samples[2], rng, {230, 128, 128}, {3, 2, 2}, 3000);
  LabelledLearnOptions opt;
  opt.unknownBound = 3.5;
  const LabelledLearnResult r = learnFromLabelledPixels(in, opt);
  const LabelledColorReport& green = r.colors[0];
  EXPECT_EQ(green.choice, "held-out likelihood");
  EXPECT_TRUE(green.kind == ModelKind::kMixture || green.kind == ModelKind::kHistogram) << modelKindName(green.kind);
  ASSERT_FALSE(green.candidates.empty());
  EXPECT_EQ(green.candidates[0].kind, ModelKind::kIndependent);
  // The valley between the two modes is not green: an independent Gaussian would label it.
  EXPECT_EQ(r.map.lookup(120, 100, 100), 0);
  EXPECT_EQ(r.map.lookup(80, 100, 100), 1);
  EXPECT_EQ(r.map.lookup(160, 100, 100), 1);
  EXPECT_EQ(r.map.lookup(230, 128, 128), 2);
}

TEST(LabelledLearning, PriorsMoveTheBoundaryTowardsTheRareColor) {
  std::mt19937 rng(13);
  LabelledInput in = twoColors();
  addSplit(in.samples[1], rng, {100, 110, 110}, {8, 4, 4}, 18000);
  addSplit(in.samples[2], rng, {130, 110, 110}, {8, 4, 4}, 2000);
  LabelledLearnOptions opt;
  opt.forceAll = ModelKind::kIndependent;
  opt.unknownBound = 0;
  auto boundary = [&](LabelledLearnOptions::Priors priors) {
    opt.priors = priors;
    const LabelledLearnResult r = learnFromLabelledPixels(in, opt);
    int y = 0;
    while (y < 255 && r.map.lookup(static_cast<uint8_t>(y), 110, 110) != 2) ++y;
    return y;
  };
  const int equal = boundary(LabelledLearnOptions::Priors::kEqual);
  const int counts = boundary(LabelledLearnOptions::Priors::kCounts);
  EXPECT_NEAR(equal, 115, 3);    // midway between the means
  EXPECT_GE(counts, equal + 4);  // 9:1 priors: log 9 / (30/64) = 4.7 code values further (2-value cells)
  const LabelledLearnResult r = learnFromLabelledPixels(in, opt);
  EXPECT_NEAR(r.colors[0].prior, 0.9, 0.01);
}

TEST(LabelledLearning, NegativeSamplesKeepTheirColorsUnlabelled) {
  std::mt19937 rng(17);
  LabelledInput in = twoColors();
  addSplit(in.samples[1], rng, {110, 100, 100}, {10, 5, 5}, 8000);
  addSplit(in.samples[2], rng, {220, 128, 128}, {6, 3, 3}, 4000);
  addSplit(in.samples[0], rng, {180, 128, 128}, {6, 3, 3}, 4000);  // a grey board
  LabelledLearnOptions opt;
  opt.unknownBound = 0;
  const LabelledLearnResult with = learnFromLabelledPixels(in, opt);
  EXPECT_EQ(with.map.lookup(180, 128, 128), 0);
  EXPECT_EQ(with.map.lookup(220, 128, 128), 2);
  EXPECT_EQ(with.map.lookup(110, 100, 100), 1);
  ASSERT_EQ(with.colors.size(), 3u);
  EXPECT_EQ(with.colors[2].name, "unknown");
  in.samples[0] = {};
  const LabelledLearnResult without = learnFromLabelledPixels(in, opt);
  EXPECT_NE(without.map.lookup(180, 128, 128), 0);    // no bound, no negatives: everything is labelled
  EXPECT_EQ(LabelledLearnOptions().unknownBound, 0);  // and that is the default
  EXPECT_EQ(without.colors.size(), 2u);
}

TEST(LabelledLearning, TheBoundIsInSigmaForGaussiansAndAShareOfOwnPixelsForOtherKinds) {
  std::mt19937 rng(19);
  LabelledInput in = twoColors();
  addSplit(in.samples[1], rng, {120, 100, 100}, {10, 10, 10}, 20000);
  LabelledLearnOptions opt;
  opt.forceAll = ModelKind::kFull;
  opt.unknownBound = 3.5;
  const LabelledLearnResult full = learnFromLabelledPixels(in, opt);
  EXPECT_EQ(full.map.lookup(150, 100, 100), 1);  // 3 sigma
  EXPECT_EQ(full.map.lookup(166, 100, 100), 0);  // 4.6 sigma
  opt.unknownBound = 0;
  EXPECT_EQ(learnFromLabelledPixels(in, opt).map.lookup(166, 100, 100), 1);

  // A histogram's bound keeps about 1 - chi2_3(3.5^2) = 99.34% of its own pixels.
  opt.forceAll = ModelKind::kHistogram;
  opt.unknownBound = 3.5;
  const LabelledLearnResult hist = learnFromLabelledPixels(in, opt);
  SampleCollector own;
  std::mt19937 again(19);
  addGaussian(own, again, {120, 100, 100}, {10, 10, 10}, 16000);
  const WeightedSamples s = own.samples();
  uint64_t kept = 0;
  for (size_t i = 0; i < s.value.size(); ++i)
    kept += s.count[i] * (hist.map.lookup(s.value[i][0], s.value[i][1], s.value[i][2]) == 1);
  EXPECT_NEAR(static_cast<double>(kept) / s.total, chi2Cdf3(3.5 * 3.5), 0.01);
  EXPECT_NEAR(chi2Cdf3(3.5 * 3.5), 0.99343, 1e-4);
}

TEST(LabelledLearning, IndependentGaussiansWithEqualPriorsAreThePapersMapExactly) {
  std::mt19937 rng(23);
  LabelledInput in = twoColors();
  addSplit(in.samples[1], rng, {110, 100, 100}, {10, 5, 5}, 5000);
  addSplit(in.samples[2], rng, {210, 128, 128}, {6, 3, 3}, 1000);
  LabelledLearnOptions opt;
  opt.forceAll = ModelKind::kIndependent;
  opt.priors = LabelledLearnOptions::Priors::kEqual;
  const LabelledLearnResult r = learnFromLabelledPixels(in, opt);
  ColorMap rebuilt;
  buildColorMap(r.set, rebuilt);
  EXPECT_TRUE(rebuilt == r.map);
  EXPECT_EQ(r.set.at(1).stats.count(), 5000u);
}

TEST(LabelledLearning, ForcedKindThatCannotFitNamesTheColor) {
  std::mt19937 rng(29);
  LabelledInput in = twoColors();
  addSplit(in.samples[1], rng, {110, 100, 100}, {10, 5, 5}, 5000);
  addSplit(in.samples[2], rng, {210, 128, 128}, {6, 3, 3}, 500);
  LabelledLearnOptions opt;
  opt.forcedKind["white"] = ModelKind::kHistogram;
  try {
    learnFromLabelledPixels(in, opt);
    FAIL() << "a histogram was fitted to 500 pixels";
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'white'"), std::string::npos) << e.what();
  }
}

TEST(LabelledLearning, AColorWithTooFewPixelsStaysOutOfTheMap) {
  std::mt19937 rng(31);
  LabelledInput in = twoColors();
  addSplit(in.samples[1], rng, {110, 100, 100}, {10, 5, 5}, 5000);
  addSplit(in.samples[2], rng, {210, 128, 128}, {6, 3, 3}, 20);
  const LabelledLearnResult r = learnFromLabelledPixels(in, {});
  EXPECT_FALSE(r.set.inMap(2));
  EXPECT_FALSE(r.models[1].has_value());
  EXPECT_NE(r.map.lookup(110, 100, 100), 2);
  EXPECT_NE(r.colors[1].choice.find("too few"), std::string::npos);
}

TEST(LabelledLearning, ThePapersRejectionIsOffByDefaultAndAnOption) {
  std::mt19937 rng(37);
  LabelledInput in = twoColors();
  addSplit(in.samples[1], rng, {110, 100, 100}, {10, 5, 5}, 5000);
  addSplit(in.samples[2], rng, {120, 100, 100}, {10, 5, 5}, 5000);  // overlaps green
  EXPECT_EQ(learnFromLabelledPixels(in, {}).colors[1].rejected, 0u);
  LabelledLearnOptions opt;
  opt.rejectDistance = 3.5;
  const LabelledLearnResult r = learnFromLabelledPixels(in, opt);
  EXPECT_GT(r.colors[1].rejected, 4000u);
  EXPECT_EQ(r.colors[1].pixels + r.colors[1].rejected, 5000u);
}

TEST(LabelledLearning, SameInputSameMap) {
  auto learn = [] {
    std::mt19937 rng(41);
    LabelledInput in = twoColors();
    addSplit(in.samples[1], rng, {110, 100, 100}, {10, 5, 5}, 8000);
    addSplit(in.samples[1], rng, {150, 96, 104}, {6, 3, 3}, 4000);
    addSplit(in.samples[2], rng, {210, 128, 128}, {6, 3, 3}, 3000);
    return learnFromLabelledPixels(in, {}).map;
  };
  EXPECT_TRUE(learn() == learn());
}

TEST(ColorSamples, EachImageIsOneFoldAndASingleImageIsFoldedByTiles) {
  EXPECT_EQ(foldOf(7, 10, 0, 0), 2);
  EXPECT_EQ(foldOf(7, 10, 100, 50), 2);  // a whole image in one fold
  EXPECT_EQ(foldOf(1, 2, 0, 0), 1);
  std::array<int, kFolds> perFold{};
  for (int ty = 0; ty < 20; ++ty)
    for (int tx = 0; tx < 20; ++tx) ++perFold[foldOf(0, 1, tx * 16, ty * 16)];
  for (int n : perFold) {
    EXPECT_GT(n, 50);  // about 80 of 400 tiles each
    EXPECT_LT(n, 110);
  }
  EXPECT_EQ(foldOf(0, 1, 3, 3), foldOf(0, 1, 15, 15));  // a tile stays in one fold
}

}  // namespace
