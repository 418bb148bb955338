// `chromaplan score`: the confusion matrix and the predicted pixels per label
// tell "nothing was predicted" from "all wrong"; several mask values naming one
// color are one row. Maps here label every cell alike, so each figure is exact.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "chromaplan/color/cpmap_io.hpp"
#include "cli_test_support.hpp"

namespace fs = std::filesystem;
using namespace cp::color;

namespace {

fs::path dir() {
  return cp::test::scratchDir("tmp_cli_score");
}
std::string file(const std::string& name) {
  return cp::test::quote(dir() / name);
}

// A map of green, white, orange whose every cell is `label` (0 = unknown).
void writeConstantMap(const std::string& name, Label label) {
  MapBundle b;
  b.set.add("green", {0, 160, 0});
  b.set.add("white", {255, 255, 255});
  b.set.add("orange", {255, 128, 0});
  std::fill(b.map.data(), b.map.data() + ColorMap::kCells, label);
  saveCpmap((dir() / name).string(), b);
}

// 10x10 photo (its pixels do not matter: the maps are constant) and a mask:
// row 0 value 0 (not labelled), rows 1-5 value 1 (field), rows 6-7 value 2
// (line), row 8 value 4 (goal), row 9 value 6 (others).
void writePhotoAndMask() {
  ASSERT_TRUE(cv::imwrite((dir() / "img.png").string(), cv::Mat(10, 10, CV_8UC3, cv::Scalar(90, 140, 60))));
  cv::Mat m(10, 10, CV_8UC1, cv::Scalar(1));
  m.row(0).setTo(0);
  m.rowRange(6, 8).setTo(2);
  m.row(8).setTo(4);
  m.row(9).setTo(6);
  ASSERT_TRUE(cv::imwrite((dir() / "mask.png").string(), m));
}

cp::test::CliResult score(const std::string& map, const std::string& classes, bool json = true) {
  return cp::test::runCli("score " + file(map) + " " + file("img.png") + " --labels " + file("mask.png") +
                              " --classes " + classes + (json ? " --json" : ""),
                          dir());
}

nlohmann::json scoreJson(const std::string& map, const std::string& classes) {
  const auto r = score(map, classes);
  EXPECT_EQ(r.code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

std::vector<int64_t> row(const nlohmann::json& j, size_t r) {
  return j["confusion"]["rows"][r]["counts"].get<std::vector<int64_t>>();
}

int64_t predictedPixels(const nlohmann::json& j, const std::string& name) {
  for (const auto& p : j["predicted"])
    if (p["name"] == name) return p["pixels"].get<int64_t>();
  ADD_FAILURE() << "no predicted entry for " << name;
  return -1;
}

}  // namespace

TEST(CliScore, SeveralValuesNamingOneColorAreOneRow) {
  writePhotoAndMask();
  writeConstantMap("white.cpmap", 2);
  const auto j = scoreJson("white.cpmap", "1=green,2=white,4=white");
  EXPECT_EQ(j["scored_pixels"], 80);
  EXPECT_EQ(j["ignored_pixels"], 20);
  ASSERT_EQ(j["classes"].size(), 2u);
  EXPECT_EQ(j["classes"][1]["name"], "white");
  EXPECT_EQ(j["classes"][1]["mask_values"], nlohmann::json::array({2, 4}));
  EXPECT_EQ(j["classes"][1]["support"], 30);
  EXPECT_DOUBLE_EQ(j["classes"][1]["recall"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["classes"][1]["precision"].get<double>(), 30.0 / 80.0);
  EXPECT_DOUBLE_EQ(j["accuracy"].get<double>(), 30.0 / 80.0);
  EXPECT_EQ(j["confusion"]["columns"], nlohmann::json::array({"unknown", "green", "white", "other"}));
  ASSERT_EQ(j["confusion"]["rows"].size(), 2u);
  EXPECT_EQ(j["confusion"]["rows"][0]["truth"], "green");
  EXPECT_EQ(row(j, 0), (std::vector<int64_t>{0, 0, 50, 0}));
  EXPECT_EQ(row(j, 1), (std::vector<int64_t>{0, 0, 30, 0}));
  EXPECT_EQ(predictedPixels(j, "white"), 80);
  EXPECT_EQ(predictedPixels(j, "orange"), 0);
}

TEST(CliScore, NothingPredictedAndAllWrongLookDifferent) {
  writePhotoAndMask();
  writeConstantMap("none.cpmap", 0);
  writeConstantMap("orange.cpmap", 3);
  const std::string classes = "1=green,2=white,4=white,6=unknown";
  const auto none = scoreJson("none.cpmap", classes);
  const auto wrong = scoreJson("orange.cpmap", classes);
  // Recall of green and white is 0 in both; the matrix and the counts tell them apart.
  EXPECT_DOUBLE_EQ(none["classes"][0]["recall"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(wrong["classes"][0]["recall"].get<double>(), 0.0);
  ASSERT_EQ(none["confusion"]["rows"].size(), 3u);
  EXPECT_EQ(none["confusion"]["rows"][2]["truth"], "unknown");
  EXPECT_EQ(row(none, 0), (std::vector<int64_t>{50, 0, 0, 0}));
  EXPECT_EQ(row(none, 2), (std::vector<int64_t>{10, 0, 0, 0}));
  EXPECT_EQ(predictedPixels(none, "unknown"), 90);
  EXPECT_EQ(row(wrong, 0), (std::vector<int64_t>{0, 0, 0, 50}));
  EXPECT_EQ(row(wrong, 1), (std::vector<int64_t>{0, 0, 0, 30}));
  EXPECT_EQ(predictedPixels(wrong, "unknown"), 0);
  EXPECT_EQ(predictedPixels(wrong, "orange"), 90);
  EXPECT_DOUBLE_EQ(none["accuracy"].get<double>(), 10.0 / 90.0);  // the 'others' row stayed unknown
  EXPECT_DOUBLE_EQ(wrong["accuracy"].get<double>(), 0.0);

  const auto text = score("none.cpmap", classes, false);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("note: nothing was predicted"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("predicted pixels per label (scored pixels): unknown 90 green 0 white 0 orange 0"),
            std::string::npos)
      << text.out;
  const auto textWrong = score("orange.cpmap", classes, false);
  ASSERT_EQ(textWrong.code, 0) << textWrong.err;
  EXPECT_EQ(textWrong.out.find("nothing was predicted"), std::string::npos) << textWrong.out;
  EXPECT_NE(textWrong.out.find("other"), std::string::npos) << textWrong.out;
}

TEST(CliScore, ClassListErrorsExitTwo) {
  writePhotoAndMask();
  writeConstantMap("white.cpmap", 2);
  for (const std::string bad : {"0=green", "1=purple", "1=green,1=white"}) {
    const auto r = score("white.cpmap", bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.err.find("--classes"), std::string::npos) << bad << ": " << r.err;
  }
  const auto background = scoreJson("white.cpmap", "2=white,6=background");
  EXPECT_EQ(background["classes"][1]["name"], "unknown");
  EXPECT_EQ(background["classes"][1]["label"], 0);
}
