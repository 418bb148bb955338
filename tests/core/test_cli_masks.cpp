// `chromaplan masks`: every value of a mask with its count and share, totals
// over several masks and a suggested --classes line; bad masks exit 2 naming
// the file.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "cli_test_support.hpp"

namespace fs = std::filesystem;

namespace {

using cp::test::quote;

fs::path dir() {
  return cp::test::scratchDir("tmp_cli_masks");
}
cp::test::CliResult run(const std::string& args) {
  return cp::test::runCli(args, dir());
}
std::string file(const std::string& name) {
  return quote(dir() / name);
}

// 10x10: value 0 on row 0, value 4 on rows 1-2, value 1 elsewhere.
void writeMask(const std::string& name, int otherValue) {
  cv::Mat m(10, 10, CV_8UC1, cv::Scalar(1));
  m.row(0).setTo(0);
  m.rowRange(1, 3).setTo(otherValue);
  ASSERT_TRUE(cv::imwrite((dir() / name).string(), m));
}

}  // namespace

TEST(CliMasks, CountsSharesTotalsAndSuggestion) {
  writeMask("a.png", 4);
  writeMask("b.png", 6);
  const auto r = run("masks " + file("a.png") + " " + file("b.png") + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["masks"].size(), 2u);
  const auto& a = j["masks"][0];
  EXPECT_EQ(a["width"], 10);
  EXPECT_EQ(a["pixels"], 100);
  ASSERT_EQ(a["values"].size(), 3u);
  EXPECT_EQ(a["values"][0]["value"], 0);
  EXPECT_EQ(a["values"][0]["pixels"], 10);
  EXPECT_EQ(a["values"][1]["value"], 1);
  EXPECT_EQ(a["values"][1]["pixels"], 70);
  EXPECT_DOUBLE_EQ(a["values"][1]["share"].get<double>(), 0.7);
  EXPECT_EQ(a["values"][2]["value"], 4);
  EXPECT_EQ(a["values"][2]["pixels"], 20);
  const auto& t = j["total"];
  EXPECT_EQ(t["masks"], 2);
  EXPECT_EQ(t["pixels"], 200);
  ASSERT_EQ(t["values"].size(), 4u);
  EXPECT_EQ(t["values"][1]["pixels"], 140);
  EXPECT_DOUBLE_EQ(t["values"][3]["share"].get<double>(), 0.1);  // value 6: 20 of 200
  EXPECT_EQ(j["suggested_classes"], "1=COLOR1,4=COLOR4,6=COLOR6");

  const auto text = run("masks " + file("a.png") + " " + file("b.png"));
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("total over 2 masks (200 pixels)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("suggested: --classes 1=COLOR1,4=COLOR4,6=COLOR6"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("'unknown'"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("0 means 'not labelled'"), std::string::npos) << text.out;
}

// Grey stored as RGB is read like learn-regions reads it; colored RGB is refused.
TEST(CliMasks, RgbMasksFollowTheLabelMaskRules) {
  cv::Mat grey(4, 6, CV_8UC3, cv::Scalar(2, 2, 2));
  ASSERT_TRUE(cv::imwrite((dir() / "grey.png").string(), grey));
  const auto ok = run("masks " + file("grey.png") + " --json");
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(nlohmann::json::parse(ok.out)["total"]["values"][0]["pixels"], 24);
  grey.at<cv::Vec3b>(1, 1) = cv::Vec3b(2, 3, 2);
  ASSERT_TRUE(cv::imwrite((dir() / "colored.png").string(), grey));
  const auto bad = run("masks " + file("colored.png"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("colored.png"), std::string::npos) << bad.err;
}

TEST(CliMasks, OnlyZeroSuggestsNothing) {
  ASSERT_TRUE(cv::imwrite((dir() / "zero.png").string(), cv::Mat(3, 3, CV_8UC1, cv::Scalar(0))));
  const auto r = run("masks " + file("zero.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.find("suggested"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no labelled pixels"), std::string::npos) << r.out;
}

TEST(CliMasks, BadInputExitsTwoNamingThePath) {
  writeMask("good.png", 2);
  fs::create_directories(dir() / "adir");
  std::ofstream(dir() / "text.png") << "not an image";
  cv::Mat wide(4, 4, CV_16UC1, cv::Scalar(1000));
  ASSERT_TRUE(cv::imwrite((dir() / "wide.png").string(), wide));
  for (const std::string name : {"missing.png", "adir", "text.png", "wide.png"}) {
    const auto r = run("masks " + file("good.png") + " " + file(name));
    EXPECT_EQ(r.code, 2) << name;
    EXPECT_NE(r.err.find((dir() / name).string()), std::string::npos) << name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << name << ": nothing printed for a half-read list";
  }
  const auto none = run("masks");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("MASK"), std::string::npos) << none.err;
}

// Issue 10: README.md said `1=white,2=green`, docs/color-maps.md `1=green,2=white`.
// Every --classes example now follows the HULKs masks (1 field green, 2 line and
// 4 goal white, 6 others unknown), and the suggestion docs/cli.md quotes for
// them is what `masks` prints on the bundled frames.
TEST(CliMasks, DocsUseTheHulksConvention) {
  const fs::path src(CHROMAPLAN_SOURCE_DIR);
  const std::map<std::string, std::string> hulks = {{"1", "green"}, {"2", "white"}, {"4", "white"}, {"6", "unknown"}};
  int examples = 0;
  for (const char* doc : {"README.md", "docs/color-maps.md", "docs/cli.md"}) {
    const std::string text = cp::test::slurp(src / doc);
    for (size_t at = text.find("--classes "); at != std::string::npos; at = text.find("--classes ", at + 1)) {
      const size_t begin = at + 10, end = text.find_first_of(" `\n]", begin);
      std::stringstream list(text.substr(begin, end - begin));
      for (std::string item; std::getline(list, item, ',');) {
        const size_t eq = item.find('=');
        if (eq == std::string::npos || item.find("COLOR") != std::string::npos) continue;
        const auto it = hulks.find(item.substr(0, eq));
        if (it == hulks.end()) continue;  // V=NAME, other values
        EXPECT_EQ(item.substr(eq + 1), it->second) << doc << ": " << text.substr(at, end - at);
        ++examples;
      }
    }
  }
  EXPECT_GE(examples, 12);

  std::string masks;
  for (const auto& e : fs::directory_iterator(src / "assets/samples/hulks-spl/masks"))
    masks += " " + cp::test::quote(e.path());
  const auto r = run("masks" + masks + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string suggested = nlohmann::json::parse(r.out)["suggested_classes"];
  EXPECT_EQ(suggested, "1=COLOR1,2=COLOR2,3=COLOR3,4=COLOR4,5=COLOR5,6=COLOR6");
  EXPECT_NE(cp::test::slurp(src / "docs/cli.md").find("--classes " + suggested), std::string::npos);
}
