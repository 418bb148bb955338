// `chromaplan learn-regions` on labelled pixels: --classes per mask, negative
// samples, the model options, and what happens with too few pixels.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/ycbcr.hpp"
#include "cli_test_support.hpp"

namespace fs = std::filesystem;
using namespace cp::color;

namespace {

fs::path dir() {
  return cp::test::scratchDir("tmp_cli_learn_regions");
}
std::string file(const std::string& name) {
  return cp::test::quote(dir() / name);
}

// An 80x60 photo: green carpet (rows 0-29), white line (rows 30-44) and a grey
// board (rows 45-59), pixels with noise; its mask holds `values` for the three.
void writePhoto(const std::string& name, std::array<int, 3> values, uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat ycc(60, 80, CV_8UC3), mask(60, 80, CV_8UC1);
  const int mean[3][3] = {{100, 100, 100}, {220, 128, 128}, {170, 128, 128}};
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x < 80; ++x) {
      const int part = y < 30 ? 0 : y < 45 ? 1 : 2;
      for (int c = 0; c < 3; ++c)
        ycc.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uint8_t>(mean[part][c] + rng.gaussian(c == 0 ? 5 : 2));
      mask.at<uint8_t>(y, x) = static_cast<uint8_t>(values[part]);
    }
  ASSERT_TRUE(cv::imwrite((dir() / (name + ".png")).string(), ycbcrToBgr(ycc)));
  ASSERT_TRUE(cv::imwrite((dir() / (name + "_mask.png")).string(), mask));
}

cp::test::CliResult learn(const std::string& args) {
  return cp::test::runCli("learn-regions " + args + " --out " + file("m.cpmap") + " --force", dir());
}

class CliLearnRegions : public ::testing::Test {
 protected:
  void SetUp() override {
    writePhoto("a", {1, 2, 6}, 1);
    writePhoto("b", {3, 5, 7}, 2);  // another team's mask values
  }
};

TEST_F(CliLearnRegions, EachClassesServesTheMasksAfterIt) {
  const auto r = learn(file("a.png") + " --classes 1=green,2=white --mask " + file("a_mask.png") + " " + file("b.png") +
                       " --classes 3=green,5=white --mask " + file("b_mask.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  // Both images' carpet: 2 x 30 x 80 pixels (the old code used only the first --classes).
  EXPECT_NE(r.out.find("green: 4800 pixels"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("white: 2400 pixels"), std::string::npos) << r.out;
}

TEST_F(CliLearnRegions, AClassesThatServesNoMaskIsAnError) {
  // Both masks come before the second --classes, so it would be silently unused.
  const auto r = learn(file("a.png") + " --mask " + file("a_mask.png") + " " + file("b.png") + " --mask " +
                       file("b_mask.png") + " --classes 1=green,2=white --classes 3=green,5=white");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("applies to no --mask"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "m.cpmap"));
}

TEST_F(CliLearnRegions, ValueZeroAndTheNameUnknownAreNotColors) {
  auto r = learn(file("a.png") + " --mask " + file("a_mask.png") + " --classes 0=green,2=white");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not labelled"), std::string::npos) << r.err;
  r = learn(file("a.png") + " --mask " + file("a_mask.png") +
            " --classes 1=green,2=white --colors unknown,green,white");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("label 0"), std::string::npos) << r.err;
}

TEST_F(CliLearnRegions, UnknownPixelsAreNegativeSamples) {
  ASSERT_EQ(learn(file("a.png") + " --mask " + file("a_mask.png") + " --classes 1=green,2=white,6=unknown").code, 0);
  MapBundle with = loadCpmap((dir() / "m.cpmap").string());
  EXPECT_EQ(with.set.size(), 2u);  // unknown is label 0, not a color
  EXPECT_EQ(with.map.lookup(170, 128, 128), 0);
  EXPECT_EQ(with.set.at(with.map.lookup(220, 128, 128)).name, "white");
  EXPECT_EQ(with.set.at(with.map.lookup(100, 100, 100)).name, "green");
  // Without them and without a bound the board is some color.
  ASSERT_EQ(
      learn(file("a.png") + " --mask " + file("a_mask.png") + " --classes 1=green,2=white --unknown-bound 0").code, 0);
  EXPECT_NE(loadCpmap((dir() / "m.cpmap").string()).map.lookup(170, 128, 128), 0);
}

TEST_F(CliLearnRegions, TooFewPixelsWarnsAndNothingLearntWritesNothing) {
  auto r = learn(file("a.png") + " --region green:0,0,80,30 --region white:0,30,4,4");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("color 'white' has 16 pixels"), std::string::npos) << r.err;
  fs::remove(dir() / "m.cpmap");
  r = learn(file("a.png") + " --region white:0,30,4,4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no color could be learnt"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir() / "m.cpmap"));
}

TEST_F(CliLearnRegions, ModelOptionsAreCheckedAndReported) {
  const std::string base = file("a.png") + " --mask " + file("a_mask.png") + " --classes 1=green,2=white";
  auto r = learn(base + " --model independent");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("white: 1200 pixels, independent (forced)"), std::string::npos) << r.out;
  r = learn(base + " --model gmm");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown color model 'gmm'"), std::string::npos) << r.err;
  r = learn(base + " --model white=histogram");  // 1200 pixels: a histogram needs 5000
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("color 'white'"), std::string::npos) << r.err;
  r = learn(base + " --model purple=full");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(learn(base + " --components 5").code, 2);
  r = learn(base + " --priors green=0.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no prior given for 'white'"), std::string::npos) << r.err;
  r = learn(base + " --priors green=1,white=3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("prior 0.75"), std::string::npos) << r.out;
}

TEST_F(CliLearnRegions, ThePapersRejectionIsAnOptionNotTheDefault) {
  // Two colors marked on overlapping pixels: the second loses them only with the rule on.
  const std::string base = file("a.png") + " --region green:0,0,80,30 --region lime:0,10,80,20";
  auto r = learn(base);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("rejected"), std::string::npos) << r.out;
  r = learn(base + " --reject-distance 3.5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rejected"), std::string::npos) << r.out;
}

}  // namespace
