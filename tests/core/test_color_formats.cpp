// Round trips through every file format and rejection of damaged files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <tuple>

#include "chromaplan/color/atlas.hpp"
#include "chromaplan/color/cmvision_io.hpp"
#include "chromaplan/color/col_io.hpp"
#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/stats_json.hpp"
#include "chromaplan/color/synthetic.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"

using namespace cp::color;
using cp::crc32;

namespace {

MapBundle sampleBundle() {
  ColorModelSet s = soccerModelSet();
  s.at(3).valid = false;
  s.at(5).enabled = false;
  s.params.unknownBound = 3.25;
  s.params.intensitySpread = 0.15;
  s.convention = YcbcrConvention::kBt601Limited;
  s.at(1).stats.add(1.0 / 3, 2.0 / 7, 1e-3);  // non-round moments
  return bundleFromSet(s);
}

template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const cp::InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

void rewriteCrc(std::vector<uint8_t>& b) {
  const uint32_t c = crc32(b.data(), b.size() - 4);
  for (int i = 0; i < 4; ++i) b[b.size() - 4 + i] = static_cast<uint8_t>(c >> (8 * i));
}

}  // namespace

TEST(Crc32, CheckValue) {
  EXPECT_EQ(crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32("56789", 5, crc32("1234", 4)), 0xCBF43926u);
}

TEST(Cpmap, RoundTripIsExact) {
  const MapBundle a = sampleBundle();
  const auto bytes = encodeCpmap(a);
  const MapBundle b = decodeCpmap(bytes, "mem.cpmap");
  EXPECT_TRUE(a.map == b.map);
  ASSERT_EQ(a.set.size(), b.set.size());
  EXPECT_EQ(b.set.params.unknownBound, 3.25);
  EXPECT_EQ(b.set.params.varianceFloor, a.set.params.varianceFloor);
  EXPECT_EQ(b.set.params.intensitySpread, 0.15);
  EXPECT_EQ(b.set.convention, YcbcrConvention::kBt601Limited);
  for (size_t k = 1; k <= a.set.size(); ++k) {
    const ColorModel &x = a.set.at(static_cast<Label>(k)), &y = b.set.at(static_cast<Label>(k));
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.display, y.display);
    EXPECT_EQ(x.enabled, y.enabled);
    EXPECT_EQ(x.valid, y.valid);
    EXPECT_EQ(x.stats.count(), y.stats.count());
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(x.stats.mean(c), y.stats.mean(c));
      EXPECT_DOUBLE_EQ(x.stats.variance(c), y.stats.variance(c));
    }
  }
  EXPECT_EQ(encodeCpmap(b), bytes);  // stable re-encoding
}

TEST(Cpmap, VersionThreeFilesAreReadWithoutIntensitySpread) {
  // A version 3 file: no intensity spread field, the records 8 bytes earlier.
  const MapBundle a = sampleBundle();
  std::vector<uint8_t> v3 = encodeCpmap(a);
  v3[8] = 3;
  v3.erase(v3.begin() + 48, v3.begin() + 56);
  const uint32_t t = static_cast<uint32_t>(v3[32] | v3[33] << 8 | v3[34] << 16 | v3[35] << 24) - 8;
  for (int i = 0; i < 4; ++i) v3[32 + i] = static_cast<uint8_t>(t >> (8 * i));
  rewriteCrc(v3);
  const MapBundle b = decodeCpmap(v3, "v3.cpmap");
  EXPECT_EQ(b.set.params.intensitySpread, 0.0);
  EXPECT_EQ(b.set.params.unknownBound, 3.25);
  ASSERT_EQ(b.set.size(), a.set.size());
  EXPECT_EQ(b.set.at(1).stats.count(), a.set.at(1).stats.count());
  EXPECT_TRUE(a.map == b.map);  // the table is authoritative
}

TEST(Cpmap, FileRoundTripAndRejections) {
  const auto dir = std::filesystem::path(CHROMAPLAN_TEST_BINARY_DIR) / "cpmap_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.cpmap").string();
  saveCpmap(path, sampleBundle());
  EXPECT_TRUE(loadCpmap(path).map == sampleBundle().map);

  const auto good = encodeCpmap(sampleBundle());
  auto truncated = std::vector<uint8_t>(good.begin(), good.end() - 100);
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(truncated, "t.cpmap"); }).find("t.cpmap: file has"), std::string::npos);
  auto tiny = std::vector<uint8_t>(good.begin(), good.begin() + 20);
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(tiny, "t.cpmap"); }).find("too small"), std::string::npos);
  auto magic = good;
  magic[0] = 'X';
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(magic, "m.cpmap"); }).find("m.cpmap: bad magic"), std::string::npos);
  auto flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(flipped, "c.cpmap"); }).find("checksum"), std::string::npos);
  auto longer = good;
  longer.push_back(0);
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(longer, "l.cpmap"); }).find("header implies"), std::string::npos);
  auto version = good;
  version[8] = 9;
  rewriteCrc(version);
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(version, "v.cpmap"); }).find("version 9"), std::string::npos);
  auto badLabel = good;
  badLabel[good.size() - 5] = 17;  // last table cell, only 5 colors
  rewriteCrc(badLabel);
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(badLabel, "b.cpmap"); }).find("label 17"), std::string::npos);
  EXPECT_NE(inputErrorOf([&] { loadCpmap((dir / "missing.cpmap").string()); }).find("missing.cpmap"),
            std::string::npos);
}

TEST(Col, RoundTripKeepsLabelsByName) {
  const MapBundle a = bundleFromSet(soccerModelSet());  // green white orange pink blue
  const auto col = encodeCol(a);
  ASSERT_EQ(col.size(), 2097152u);
  EXPECT_EQ(col[ColorMap::index(110, 105, 100)], 1);  // FIELD_GREEN
  EXPECT_EQ(col[ColorMap::index(215, 128, 128)], 2);  // WHITE
  EXPECT_EQ(col[ColorMap::index(70, 175, 100)], 5);   // BLUE
  const MapBundle b = decodeCol(col, "x.col");
  ASSERT_EQ(b.set.size(), 7u);
  size_t labelled = 0;
  for (size_t i = 0; i < ColorMap::kCells; ++i) {
    const Label la = a.map.data()[i], lb = b.map.data()[i];
    ASSERT_EQ(la == 0, lb == 0) << i;
    if (la) {
      ++labelled;
      ASSERT_EQ(a.set.at(la).name, b.set.at(lb).name) << i;
    }
  }
  EXPECT_GT(labelled, 1000u);
  EXPECT_EQ(encodeCol(b), col);  // exact bytes after a second trip
}

// The reusing overloads (for loops such as the fuzz targets) must forget the bundle
// or bytes they were given: same result as a fresh decode or encode.
TEST(Cpmap, DecodeAndEncodeIntoUsedStorageForgetTheOldContents) {
  const MapBundle first = sampleBundle();
  ColorModelSet other = soccerModelSet();
  other.add("red_bag", Rgb{200, 0, 0});
  other.params.unknownBound = 2.5;
  const MapBundle second = bundleFromSet(other);
  std::vector<uint8_t> bytes = encodeCpmap(first);
  encodeCpmap(second, bytes);
  EXPECT_EQ(bytes, encodeCpmap(second));
  MapBundle reused;
  decodeCpmap(encodeCpmap(first), "first.cpmap", reused);
  decodeCpmap(bytes, "second.cpmap", reused);
  const MapBundle fresh = decodeCpmap(bytes, "second.cpmap");
  EXPECT_TRUE(reused.map == fresh.map);
  ASSERT_EQ(reused.set.size(), fresh.set.size());
  EXPECT_EQ(reused.set.params.unknownBound, 2.5);
  EXPECT_EQ(reused.set.convention, fresh.set.convention);
  EXPECT_EQ(encodeCpmap(reused), bytes);
}

TEST(Col, DecodeAndEncodeIntoUsedStorageForgetTheOldContents) {
  const MapBundle soccer = bundleFromSet(soccerModelSet());
  std::vector<uint8_t> col(ColorMap::kCells, 0);
  col[12345] = 6;  // one yellow cell
  std::vector<uint8_t> out = encodeCol(soccer);
  MapBundle reused;
  decodeCol(encodeCol(soccer), "soccer.col", {}, reused);
  decodeCol(col, "one.col", {"green", "yellow"}, reused);
  const MapBundle fresh = decodeCol(col, "one.col", {"green", "yellow"});
  EXPECT_TRUE(reused.map == fresh.map);
  ASSERT_EQ(reused.set.size(), 2u);
  EXPECT_EQ(reused.set.at(2).name, "yellow");
  encodeCol(reused, ColUnmapped::kError, nullptr, out);
  EXPECT_EQ(out, col);
}

TEST(Col, UnmappableNamesAndBadFiles) {
  ColorModelSet s = soccerModelSet();
  s.add("teal", {0, 128, 128});
  s.at(6).stats = GaussStats::fromMoments(10, {60, 60, 60}, {9, 9, 9});
  const MapBundle b = bundleFromSet(s);
  EXPECT_NE(inputErrorOf([&] { encodeCol(b); }).find("'teal'"), std::string::npos);
  const auto col = encodeCol(b, ColUnmapped::kUndefined);
  EXPECT_EQ(col[ColorMap::index(60, 60, 60)], 0);
  EXPECT_NE(inputErrorOf([&] { decodeCol(std::vector<uint8_t>(100), "s.col"); }).find("s.col"), std::string::npos);
  auto bad = col;
  bad[5] = 8;
  EXPECT_NE(inputErrorOf([&] { decodeCol(bad, "v.col"); }).find("label 8"), std::string::npos);
  EXPECT_EQ(decodeCol(bad, "v.col", {"a=1", "b=2", "c=3", "d=4", "e=5", "f=6", "g=7", "h=8"}).set.at(8).name, "h");
  // Names are matched to their UT number, so any order gives our labels back.
  const MapBundle named =
      decodeCol(encodeCol(b, ColUnmapped::kUndefined), "n.col", {"white", "green", "orange", "pink", "blue", "teal=9"});
  EXPECT_EQ(named.set.at(1).name, "white");
  EXPECT_EQ(named.map.lookup(215, 128, 128), 1);
  EXPECT_EQ(named.map.lookup(110, 105, 100), 2);
  EXPECT_NE(inputErrorOf([&] { decodeCol(col, "n.col", {"teal"}); }).find("teal=K"), std::string::npos);
  EXPECT_NE(inputErrorOf([&] { decodeCol(col, "n.col", {"white", "w2=2"}); }).find("named twice"), std::string::npos);
  EXPECT_EQ(utColNumber("Field_Green"), 1);
  EXPECT_EQ(utColNumber("ROBOT WHITE"), 7);
  EXPECT_EQ(utColNumber("teal"), -1);
}

TEST(Cmvision, SigmaBoxSemantics) {
  const MapBundle a = bundleFromSet(soccerModelSet());
  for (double k : {2.0, 3.0}) {
    const std::string text = encodeCmvision(a, k);
    const MapBundle b = decodeCmvision(text, "colors.txt");
    ASSERT_EQ(b.set.size(), 5u);
    // Boxes are mean +- k sigma widened to whole cells; a cell is in a box only
    // if both of its values are; overlaps go to the first color. Checked
    // independently of the decoder.
    int lo[5][3], hi[5][3];
    for (int l = 0; l < 5; ++l) {
      EXPECT_EQ(b.set.at(static_cast<Label>(l + 1)).name, a.set.at(static_cast<Label>(l + 1)).name);
      EXPECT_EQ(b.set.at(static_cast<Label>(l + 1)).display, a.set.at(static_cast<Label>(l + 1)).display);
      for (int c = 0; c < 3; ++c) {
        const double m = a.set.at(static_cast<Label>(l + 1)).stats.mean(c),
                     s = std::sqrt(a.set.variance(static_cast<Label>(l + 1), c));
        lo[l][c] = std::max(0, static_cast<int>(std::lround(m - k * s))) / 2 * 2;
        hi[l][c] = std::min(255, static_cast<int>(std::lround(m + k * s))) / 2 * 2 + 1;
      }
    }
    for (int iy = 0; iy < 128; ++iy)
      for (int icb = 0; icb < 128; ++icb)
        for (int icr = 0; icr < 128; ++icr) {
          const int v[3] = {iy, icb, icr};
          Label want = 0;
          for (int l = 0; l < 5 && !want; ++l) {
            bool in = true;
            for (int c = 0; c < 3; ++c) in = in && lo[l][c] <= 2 * v[c] && 2 * v[c] + 1 <= hi[l][c];
            if (in) want = static_cast<Label>(l + 1);
          }
          ASSERT_EQ(b.map.cell(iy, icb, icr), want);
        }
    EXPECT_EQ(b.map.lookup(215, 128, 128), 2);
    EXPECT_EQ(b.map.lookup(140, 80, 200), 3);
  }
}

TEST(Cmvision, ParsesHandWrittenAndRejectsMalformed) {
  const std::string ok =
      "# comment\n[Colors]\n(255,128,  0) 0.5000 3 Ball_Orange\n(0,0,255) 0.5 1 Blue\n\n[Thresholds]\n"
      "( 10:20, 30:40, 50:60)\n(0:255,0:255,0:255)\n";
  const MapBundle b = decodeCmvision(ok, "c.txt");
  EXPECT_EQ(b.set.at(1).name, "Ball_Orange");
  EXPECT_EQ(b.map.lookup(15, 35, 55), 1);  // overlap: first color wins
  EXPECT_EQ(b.map.lookup(100, 35, 55), 2);
  EXPECT_NE(
      inputErrorOf([&] { decodeCmvision("[Colors]\n(1,2,3) 0.5 1 A\n", "c.txt"); }).find("1 [Colors] lines but 0"),
      std::string::npos);
  EXPECT_NE(inputErrorOf([&] { decodeCmvision("[Colors]\n(1,2) 0.5 1 A\n", "c.txt"); }).find("c.txt:2"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] {
              decodeCmvision("[Colors]\n(1,2,3) 0.5 1 A\n[Thresholds]\n(9:3,0:1,0:1)\n", "c.txt");
            }).find("c.txt:4"),
            std::string::npos);
  EXPECT_NE(inputErrorOf([&] { decodeCmvision("", "e.txt"); }).find("no [Colors]"), std::string::npos);
}

TEST(StatsJson, RoundTripAndErrors) {
  const MapBundle a = sampleBundle();
  const auto j = nlohmann::json::parse(statsToJson(a.set).dump(2));
  const ColorModelSet b = statsFromJson(j, "s.json");
  ASSERT_EQ(b.size(), a.set.size());
  EXPECT_EQ(b.convention, a.set.convention);
  EXPECT_EQ(b.params.unknownBound, a.set.params.unknownBound);
  EXPECT_EQ(b.params.intensitySpread, 0.15);
  for (size_t k = 1; k <= b.size(); ++k) {
    const ColorModel &x = a.set.at(static_cast<Label>(k)), &y = b.at(static_cast<Label>(k));
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.enabled, y.enabled);
    EXPECT_EQ(x.stats.count(), y.stats.count());
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(x.stats.mean(c), y.stats.mean(c));  // JSON doubles round-trip exactly
      EXPECT_DOUBLE_EQ(x.stats.variance(c), y.stats.variance(c));
    }
  }
  ColorMap m1, m2;
  buildColorMap(a.set, m1);
  buildColorMap(b, m2);
  EXPECT_TRUE(m1 == m2);
  auto bad = j;
  bad["colors"][1]["mean"][2] = "x";
  EXPECT_NE(inputErrorOf([&] { statsFromJson(bad, "s.json"); }).find("s.json: $.colors[1].mean"), std::string::npos);
  bad = j;
  bad.erase("unknown_bound");
  EXPECT_NE(inputErrorOf([&] { statsFromJson(bad, "s.json"); }).find("unknown_bound: missing"), std::string::npos);
  bad = j;
  bad["intensity_spread"] = -1;
  EXPECT_NE(inputErrorOf([&] { statsFromJson(bad, "s.json"); }).find("intensity_spread: must be non-negative"),
            std::string::npos);
  bad.erase("intensity_spread");  // files written before the spread existed: none
  EXPECT_EQ(statsFromJson(bad, "s.json").params.intensitySpread, 0.0);
}

TEST(Atlas, ShowsDisplayColors) {
  const MapBundle a = bundleFromSet(soccerModelSet());
  const cv::Mat img = renderAtlas(a, 2);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.type(), CV_8UC3);
  EXPECT_GE(img.cols, 4 * 256);
  // Slice 13 is Y cell 108 (Y = 216): white's (Cb, Cr) = (128,128) -> cell (64, 64).
  const int s = 13, ox = 6 + (s % 4) * (256 + 6), oy = 6 + (s / 4) * (256 + 18 + 6) + 18;
  const cv::Vec3b px = img.at<cv::Vec3b>(oy + (127 - 64) * 2, ox + 64 * 2);
  EXPECT_EQ(px, cv::Vec3b(255, 255, 255));
}

// Probe finding 7: crafted maps whose checksum is right but whose fields are not.
TEST(Cpmap, RejectsCraftedFieldsByName) {
  const auto good = encodeCpmap(sampleBundle());
  auto crafted = [&](size_t at, const void* bytes, size_t n) {
    auto b = good;
    std::memcpy(b.data() + at, bytes, n);
    rewriteCrc(b);
    return inputErrorOf([&] { decodeCpmap(b, "x.cpmap"); });
  };
  const double nan = std::nan(""), huge = 1e308;
  EXPECT_NE(crafted(16, &nan, 8).find("unknown bound is NaN"), std::string::npos);
  const uint8_t one = 1;
  EXPECT_NE(crafted(14, &one, 1).find("reserved bytes"), std::string::npos);
  const double negative = -0.1;
  EXPECT_NE(crafted(48, &negative, 8).find("intensity spread must be non-negative"), std::string::npos);
  EXPECT_NE(crafted(48, &nan, 8).find("intensity spread must be non-negative"), std::string::npos);
  // Color 1 ("green", 5 bytes) starts at 56: len, name, r g b, flags at 56+1+5+3.
  const uint8_t flags = 0x83;
  EXPECT_NE(crafted(65, &flags, 1).find("color 1: flags 0x83 has undefined bits"), std::string::npos);
  EXPECT_NE(crafted(66 + 8, &huge, 8).find("color 1: mean Y = "), std::string::npos);
  const double bigVar = 2e4;
  EXPECT_NE(crafted(66 + 8 + 24 + 8, &bigVar, 8).find("variance Cb"), std::string::npos);
  const uint64_t zero = 0;
  EXPECT_NE(crafted(66, &zero, 8).find("color 1: pixel count is 0 but the statistics are not"), std::string::npos);
  const uint8_t bad[2] = {0xC3, 0x28};  // invalid UTF-8 in the name
  EXPECT_NE(crafted(57, bad, 2).find("not valid UTF-8"), std::string::npos);
  const uint8_t nul = 0;
  EXPECT_NE(crafted(58, &nul, 1).find("control character"), std::string::npos);
}

TEST(StatsJson, RejectsBadLabelsCountsVersionsAndMeans) {
  const auto j = statsToJson(sampleBundle().set);
  auto err = [&](const std::function<void(nlohmann::json&)>& edit) {
    auto b = j;
    edit(b);
    return inputErrorOf([&] { statsFromJson(b, "s.json"); });
  };
  EXPECT_NE(err([](auto& b) { b["colors"][0]["label"] = 0; }).find("$.colors[0].label: 0 is outside 1..5"),
            std::string::npos);
  EXPECT_NE(err([](auto& b) { b["colors"][0]["label"] = 99; }).find("99 is outside 1..5"), std::string::npos);
  EXPECT_NE(err([](auto& b) { b["colors"][1]["label"] = 1; }).find("also the label of colors[0]"), std::string::npos);
  EXPECT_NE(err([](auto& b) { b["colors"][0].erase("label"); }).find("label: missing"), std::string::npos);
  EXPECT_NE(err([](auto& b) {
              b["colors"][0]["count"] = 18446744073709551615ull;
            }).find("count: 18446744073709551615 is outside"),
            std::string::npos);
  EXPECT_NE(err([](auto& b) { b["colors"][0]["count"] = 9223372036854775808ull; }).find(".count:"), std::string::npos);
  EXPECT_NE(err([](auto& b) { b["colors"][0]["count"] = 1.8446744073709552e19; }).find(".count: expected an integer"),
            std::string::npos);
  EXPECT_NE(err([](auto& b) { b["version"] = 3; }).find("$.version: 3 is not supported"), std::string::npos);
  EXPECT_NE(err([](auto& b) { b["version"] = 1.0000000001; }).find("$.version"), std::string::npos);
  EXPECT_NE(err([](auto& b) { b["colors"][2]["mean"][1] = 300; }).find("colors[2]: mean Cb = 300"), std::string::npos);
  EXPECT_NE(err([](auto& b) { b["colors"][2]["mean"][0] = -1; }).find("mean Y"), std::string::npos);
  EXPECT_NE(err([](auto& b) { b["colors"][2]["enabled"] = 3; }).find("enabled: expected true or false"),
            std::string::npos);
  // Labels are honoured: colors listed in another order go to their labels.
  auto swapped = j;
  std::swap(swapped["colors"][0], swapped["colors"][1]);
  const ColorModelSet s = statsFromJson(swapped, "s.json");
  EXPECT_EQ(s.at(1).name, sampleBundle().set.at(1).name);
  EXPECT_EQ(s.at(2).name, sampleBundle().set.at(2).name);
}

TEST(Cmvision, RejectsNulAndSpacesAndWarnsWithoutBlankLine) {
  const std::string nul = std::string("[Colors]\n(1,2,3) 0.5 1 a") + '\0' + "b\n\n[Thresholds]\n(0:1,0:1,0:1)\n";
  EXPECT_NE(inputErrorOf([&] { decodeCmvision(nul, "n.txt"); }).find("control character"), std::string::npos);
  EXPECT_NE(inputErrorOf([&] {
              decodeCmvision("[Colors]\n(1,2,3) 0.5 1 robot white\n\n[Thresholds]\n(0:1,0:1,0:1)\n", "s.txt");
            }).find("s.txt:2: color name 'robot white' contains a space"),
            std::string::npos);
  std::vector<std::string> warnings;
  decodeCmvision("[Colors]\n(1,2,3) 0.5 1 a\n[Thresholds]\n(0:1,0:1,0:1)\n", "w.txt", &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("w.txt:3: no blank line before [Thresholds]"), std::string::npos);
  warnings.clear();
  decodeCmvision("[Colors]\n(1,2,3) 0.5 1 a\n\n[Thresholds]\n(0:1,0:1,0:1)\n", "w.txt", &warnings);
  EXPECT_TRUE(warnings.empty());
}

TEST(Cmvision, ImportNeverWidensABox) {
  // 118:138 holds cells 59..69 fully; 119:139 only 60..69 (cell 59 has 118, which is outside).
  for (const auto& [box, lo, hi] :
       {std::tuple{"(118:138,0:255,0:255)", 59, 68}, std::tuple{"(119:139,0:255,0:255)", 60, 69}}) {
    const MapBundle b =
        decodeCmvision(std::string("[Colors]\n(1,2,3) 0.5 1 a\n\n[Thresholds]\n") + box + "\n", "c.txt");
    for (int iy = 0; iy < 128; ++iy) EXPECT_EQ(b.map.cell(iy, 5, 5) == 1, iy >= lo && iy <= hi) << box << " " << iy;
  }
}

TEST(Utf8, ColorNamesMustBeValid) {
  ColorModelSet s;
  EXPECT_NO_THROW(s.add("gr\xC3\xBCn", {}));  // "grün"
  EXPECT_THROW(s.add("bad\xC3", {}), cp::InputError);
  EXPECT_THROW(s.add("\xC0\xAF", {}), cp::InputError);          // overlong '/'
  EXPECT_THROW(s.add("\xED\xA0\x80", {}), cp::InputError);      // surrogate
  EXPECT_THROW(s.add("\xF4\x90\x80\x80", {}), cp::InputError);  // above U+10FFFF
  EXPECT_THROW(s.add("tab\there", {}), cp::InputError);
}

TEST(GaussStats, VarianceFromAFileIsReturnedExactly) {
  const std::array<double, 3> m{100, 120, 130}, v{0.1, 1.0 / 3, 17.7};
  const GaussStats s = GaussStats::fromMoments(3, m, v);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(s.variance(c), v[c]);
  GaussStats t = s;
  t.add(100, 120, 130);  // then it is a running statistic again
  EXPECT_NEAR(t.variance(0), 0.1 * 3 / 4, 1e-12);
}
