// Regression tests for the outside probe's smaller CLI findings (issue 12, probe 8),
// run as the real binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "cli_test_support.hpp"

namespace fs = std::filesystem;

namespace {

using cp::test::slurp;

const std::string kWorld = std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json";

fs::path base() {
  return cp::test::scratchDir("tmp_cli_guards");
}
cp::test::CliResult run(const std::string& args) {
  return cp::test::runCli(args, base());
}
std::string q(const fs::path& p) {
  return cp::test::quote(p);
}

TEST(CliGuards, ReplayFramesOutRefusesANonEmptyDirectoryWithoutForce) {
  const fs::path sim = base() / "sim", frames = base() / "frames";
  ASSERT_EQ(run("simulate " + q(kWorld) + " --frames 3 --out " + q(sim)).code, 0);
  const std::string replay = "replay " + q(sim / "run.cplog") + " --frames-out " + q(frames);
  ASSERT_EQ(run(replay).code, 0);
  const fs::path first = frames / "frame_00000.png";
  ASSERT_TRUE(fs::exists(first));
  const std::string before = slurp(first);
  cp::test::CliResult r = run(replay);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(first), before);
  // --force replaces the earlier frames, and only them.
  const fs::path stale = frames / "frame_99999.png", mine = frames / "notes.txt";
  fs::copy_file(first, stale);
  { std::ofstream(mine) << "keep"; }
  r = run(replay + " --force");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(first));
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(mine));
}

TEST(CliGuards, ReplayVerifyPassesALearnLog) {
  // Logs of `learn` hold frames without images (the planner's vision rate);
  // docs/cli.md and the command agree that they verify.
  const fs::path out = base() / "learn";
  ASSERT_EQ(run("learn " + q(kWorld) + " --quiet --out " + q(out)).code, 0);
  const cp::test::CliResult r = run("replay " + q(out / "run.cplog") + " --verify");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("verify:      ok"), std::string::npos) << r.out;
  const std::string doc = slurp(fs::path(CHROMAPLAN_SOURCE_DIR) / "docs" / "cli.md");
  EXPECT_EQ(doc.find("currently reports each of them as a problem"), std::string::npos);
}

TEST(CliGuards, SegmentWithADirectoryAsTheMapIsBadInput) {
  const fs::path img = base() / "img.png";
  ASSERT_TRUE(cv::imwrite(img.string(), cv::Mat(8, 8, CV_8UC3, cv::Scalar(40, 200, 40))));
  cp::test::CliResult r = run("segment " + q(base()) + " " + q(img) + " --out " + q(base() / "seg.png"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("directory"), std::string::npos) << r.err;
  r = run("segment " + q(img) + " " + q(base()) + " --out " + q(base() / "seg.png"));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(base() / "seg.png"));
}

class CliMask : public ::testing::Test {
 protected:
  void SetUp() override {
    // Left half white, right half green; the mask marks them 1 and 2.
    cv::Mat img(20, 40, CV_8UC3, cv::Scalar(230, 230, 230));
    img(cv::Rect(20, 0, 20, 20)).setTo(cv::Scalar(30, 160, 30));
    ASSERT_TRUE(cv::imwrite(p("img.png"), img));
    mask_ = cv::Mat(20, 40, CV_8UC1, cv::Scalar(1));
    mask_(cv::Rect(20, 0, 20, 20)).setTo(2);
  }
  std::string p(const std::string& name) const { return (base() / name).string(); }
  cp::test::CliResult learn(const std::string& maskName, const std::string& classes) const {
    return run("learn-regions " + q(p("img.png")) + " --mask " + q(p(maskName)) + " --classes " + classes + " --out " +
               q(p("m.cpmap")));
  }
  cv::Mat mask_;
};

TEST_F(CliMask, AMaskThatMatchesNoListedClassIsBadInputAndWritesNothing) {
  ASSERT_TRUE(cv::imwrite(p("zero.png"), cv::Mat::zeros(mask_.size(), CV_8UC1)));
  cp::test::CliResult r = learn("zero.png", "1=white,2=green");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("no pixel of any --mask has value 1"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(p("m.cpmap")));
  ASSERT_TRUE(cv::imwrite(p("mask.png"), mask_));
  r = learn("mask.png", "1=white,3=pink");  // 3 is in no mask
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(p("m.cpmap")));
  EXPECT_EQ(learn("mask.png", "1=white,2=green").code, 0);
  EXPECT_TRUE(fs::exists(p("m.cpmap")));
}

TEST_F(CliMask, AGreyMaskStoredAsRgbIsReadButAColourMaskIsRefused) {
  cv::Mat grey3;
  cv::merge(std::vector<cv::Mat>{mask_, mask_, mask_}, grey3);
  ASSERT_TRUE(cv::imwrite(p("grey3.png"), grey3));
  EXPECT_EQ(learn("grey3.png", "1=white,2=green").code, 0);
  fs::remove(p("m.cpmap"));
  cv::Mat colour = grey3.clone();
  colour.at<cv::Vec3b>(0, 0) = cv::Vec3b(1, 2, 1);
  ASSERT_TRUE(cv::imwrite(p("colour.png"), colour));
  const cp::test::CliResult r = learn("colour.png", "1=white,2=green");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("single-channel"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(p("m.cpmap")));
}

TEST(CliGuards, AStrayArgumentIsNamed) {
  // Pasted from the README's usage line, brackets and all.
  const cp::test::CliResult r = run("learn " + q(kWorld) + " --out " + q(base() / "o") + " [--no-recovery]");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'[--no-recovery]'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("square brackets"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(base() / "o"));
  const cp::test::CliResult m = run("segment " + q(kWorld) + " --out " + q(base() / "s.png"));
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.err.find("missing IMAGE"), std::string::npos) << m.err;
}

TEST(CliGuards, BackgroundModelOnAndOffTogetherIsBadInputAndStartsNothing) {
  for (const std::string& cmd : {"learn " + q(kWorld) + " --out " + q(base() / "bg"),
                                 "eval " + q(kWorld) + " --trials 1 --json " + q(base() / "bg.json")}) {
    const cp::test::CliResult r = run(cmd + " --background-model --no-background-model");
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_NE(r.err.find("--background-model and --no-background-model contradict"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(base() / "bg"));
  EXPECT_FALSE(fs::exists(base() / "bg.json"));
}

}  // namespace
