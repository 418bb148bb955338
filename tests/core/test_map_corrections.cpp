// The map corrections layer: applying, rebuilding, the .cpmap corrections
// section (version 3 and later; reading versions 1 to 3), and every export format.
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/map_corrections.hpp"
#include "chromaplan/color/stats_json.hpp"
#include "chromaplan/color/synthetic.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"

using namespace cp::color;

namespace {

// The soccer colors (green white orange pink blue). Corrections: a block of
// orange far from every color, a block cut out of white, and a later edit that
// gives part of the orange block to blue. Blocks span whole 16x4x4 value
// boxes, so the SSL-Vision LUT (coarser cells) can hold them too.
constexpr Label kGreen = 1, kWhite = 2, kOrange = 3, kBlue = 5;

MapCorrection block(Label label, int y0, int cb0, int cr0) {
  std::vector<std::array<uint8_t, 3>> px;
  for (int y = y0; y < y0 + 16; ++y)
    for (int cb = cb0; cb < cb0 + 4; ++cb)
      for (int cr = cr0; cr < cr0 + 4; ++cr)
        px.push_back({static_cast<uint8_t>(y), static_cast<uint8_t>(cb), static_cast<uint8_t>(cr)});
  return correctionOfPixels(px, label);
}

MapBundle correctedBundle() {
  MapBundle b = bundleFromSet(soccerModelSet());
  b.corrections = {block(kOrange, 32, 32, 224), block(0, 208, 128, 128), block(kBlue, 32, 32, 224)};
  b.corrections[2].cells.resize(8);  // only part of the orange block
  applyCorrections(b.corrections, b.map);
  return b;
}

std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const cp::InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

uint32_t le32(const std::vector<uint8_t>& b, size_t at) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= uint32_t{b[at + i]} << (8 * i);
  return v;
}
void put32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(v >> (8 * i));
}
void rewriteCrc(std::vector<uint8_t>& b) {
  put32(b, b.size() - 4, cp::crc32(b.data(), b.size() - 4));
}

// A version 2 (or 1) file as those versions' writers laid it out (docs/color-maps.md):
// no corrections section, and version 1 has no luma floor at offset 40.
// The bytes an older writer stored: version 3 has no intensity spread (bytes
// 48..56), version 2 no corrections section either, version 1 no luma floor.
std::vector<uint8_t> olderCpmap(const MapBundle& b, uint16_t version) {
  MapBundle plain = b;
  if (version < 3) plain.corrections.clear();
  plain.set.params.intensitySpread = 0;
  std::vector<uint8_t> f = encodeCpmap(plain);
  uint32_t offset = le32(f, 32);
  if (version < 3) {
    EXPECT_EQ(le32(f, offset - 4), 0u);  // the empty corrections section: its count
    f.erase(f.begin() + offset - 4, f.begin() + offset);
    offset -= 4;
  }
  f.erase(f.begin() + 48, f.begin() + 56);
  offset -= 8;
  if (version == 1) {
    f.erase(f.begin() + 40, f.begin() + 48);
    offset -= 8;
  }
  f[8] = static_cast<uint8_t>(version);
  f[9] = 0;
  put32(f, 32, offset);
  rewriteCrc(f);
  return f;
}

size_t cellOf(int y, int cb, int cr) {
  return ColorMap::index(static_cast<uint8_t>(y), static_cast<uint8_t>(cb), static_cast<uint8_t>(cr));
}

}  // namespace

TEST(MapCorrections, LaterEditsWinAndARebuildKeepsThem) {
  const MapBundle b = correctedBundle();
  const MapBundle plain = bundleFromSet(soccerModelSet());
  const MapCorrection& part = b.corrections[2];
  EXPECT_EQ(plain.map.data()[cellOf(40, 33, 225)], 0);  // far from every color
  EXPECT_EQ(b.map.data()[part.cells.front()], kBlue);
  EXPECT_EQ(b.map.data()[b.corrections[0].cells[8]], kOrange);
  EXPECT_EQ(plain.map.data()[cellOf(215, 129, 129)], kWhite);
  EXPECT_EQ(b.map.data()[cellOf(215, 129, 129)], 0);
  EXPECT_EQ(b.corrections[0].cells.size(), 8u * 2 * 2);
  EXPECT_EQ(correctedCellCount(b.corrections), 32u + 32u + 8u);

  // A rebuild from changed models keeps every correction on top.
  MapBundle r = b;
  r.set.at(kWhite).stats = GaussStats::fromMoments(400, {200, 128, 128}, {400, 20, 20});
  rebuildMap(r);
  EXPECT_EQ(r.map.data()[cellOf(215, 129, 129)], 0);
  EXPECT_EQ(r.map.data()[cellOf(190, 129, 129)], kWhite);
  EXPECT_EQ(r.map.data()[part.cells.front()], kBlue);
  EXPECT_EQ(r.map.data()[b.corrections[0].cells[8]], kOrange);
  EXPECT_TRUE(bundleFromSet(r.set, r.corrections).map == r.map);
  EXPECT_EQ(mapSummary(r), "5 colors, 3 corrections (72 cells)");
}

TEST(MapCorrections, CpmapRoundTripIsExact) {
  const MapBundle a = correctedBundle();
  const std::vector<uint8_t> bytes = encodeCpmap(a);
  EXPECT_EQ(le32(bytes, 8) & 0xffff, 4u);
  const MapBundle b = decodeCpmap(bytes, "c.cpmap");
  EXPECT_TRUE(b.corrections == a.corrections);
  EXPECT_TRUE(b.map == a.map);
  EXPECT_EQ(encodeCpmap(b), bytes);
}

TEST(MapCorrections, OlderCpmapVersionsStillLoad) {
  MapBundle a = correctedBundle();
  a.set.params.intensitySpread = 0.15;
  for (uint16_t v : {1, 2, 3}) {
    const MapBundle b = decodeCpmap(olderCpmap(a, v), "old.cpmap");
    EXPECT_EQ(b.corrections.empty(), v < 3) << v;
    if (v == 3) {
      EXPECT_TRUE(b.corrections == a.corrections);
    }
    EXPECT_TRUE(b.map == a.map) << v;  // the corrections are in its table, as an older writer stored it
    EXPECT_EQ(b.set.params.intensitySpread, 0.0) << v;  // no spread before version 4
    ASSERT_EQ(b.set.size(), a.set.size());
    for (Label l = 1; l <= a.set.size(); ++l) EXPECT_EQ(b.set.at(l).name, a.set.at(l).name);
    // Saving it again writes version 4.
    EXPECT_EQ(encodeCpmap(b)[8], 4);
  }
  // The fixtures are really the old layouts: a newer version stamped on fails.
  for (uint16_t v : {2, 3}) {
    std::vector<uint8_t> lie = olderCpmap(a, v);
    lie[8] = static_cast<uint8_t>(v + 1);
    rewriteCrc(lie);
    EXPECT_NE(inputErrorOf([&] { decodeCpmap(lie, "lie.cpmap"); }), "<no InputError>") << v;
  }
}

TEST(MapCorrections, BadCorrectionsSectionsNameTheFileAndRecord) {
  const MapBundle a = correctedBundle();
  const std::vector<uint8_t> good = encodeCpmap(a);
  // Section layout: u32 count, then per correction u8 label, 3 reserved, u32 cells, cells.
  size_t p = 56;
  for (Label l = 1; l <= a.set.size(); ++l) p += 1 + good[p] + 4 + 8 + 48;
  ASSERT_EQ(le32(good, p), 3u);
  const size_t first = p + 4, second = first + 8 + 4 * a.corrections[0].cells.size();

  auto label = good;
  label[second] = 6;  // 5 colors
  rewriteCrc(label);
  EXPECT_EQ(inputErrorOf([&] { decodeCpmap(label, "x.cpmap"); }),
            "x.cpmap: correction 2: label 6 but only 5 colors are defined");

  auto cell = good;
  put32(cell, first + 8, 1u << 21);
  rewriteCrc(cell);
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(cell, "x.cpmap"); }).find("x.cpmap: correction 1: cell 2097152 is outside"),
            std::string::npos);

  auto order = good;
  put32(order, first + 12, le32(good, first + 8));
  rewriteCrc(order);
  EXPECT_NE(
      inputErrorOf([&] { decodeCpmap(order, "x.cpmap"); }).find("correction 1: cells are not strictly increasing"),
      std::string::npos);

  auto reserved = good;
  reserved[first + 2] = 1;
  rewriteCrc(reserved);
  EXPECT_EQ(inputErrorOf([&] { decodeCpmap(reserved, "x.cpmap"); }), "x.cpmap: correction 1: reserved bytes must be 0");

  // More cells declared than the section holds, with a consistent header and CRC.
  auto truncated = good;
  put32(truncated, second + 4, le32(good, second + 4) + 1000);
  rewriteCrc(truncated);
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(truncated, "x.cpmap"); }).find("x.cpmap: correction 2: truncated"),
            std::string::npos);
  auto count = good;
  put32(count, p, 4);
  rewriteCrc(count);
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(count, "x.cpmap"); }).find("x.cpmap: correction 4 of 4: truncated"),
            std::string::npos);
  // Cut bytes off the end: the size check names the file.
  const std::vector<uint8_t> cut(good.begin(), good.end() - 7);
  EXPECT_NE(inputErrorOf([&] { decodeCpmap(cut, "x.cpmap"); }).find("x.cpmap: file has"), std::string::npos);
}

TEST(MapCorrections, EveryFormatExportsTheCorrectedTable) {
  const MapBundle a = correctedBundle();
  const MapBundle plain = bundleFromSet(soccerModelSet());
  const std::vector<size_t> probes = {cellOf(40, 33, 225), cellOf(40, 35, 227), cellOf(215, 129, 129),
                                      a.corrections[2].cells.front()};
  int tested = 0;
  for (const ColorFormat& f : colorFormats()) {
    if (!f.encode) continue;
    FormatOptions o = f.runOptions;
    const Encoded e = f.encode(a, o);
    EXPECT_FALSE(e.bytes == f.encode(plain, o).bytes) << f.name << ": the corrections changed nothing";
    ++tested;
    if (!f.decode) continue;
    const MapBundle b = f.decode(e.bytes, "mem." + f.name, {}).bundle;
    if (f.name == "cmvision") continue;  // boxes per channel: its agreement is reported, not exact
    // The SSL-Vision LUT's cells are 8x2x2 of ours: the partial blue edit is outvoted there.
    for (size_t cell : probes) {
      if (f.name == "ssl-lut" && cell == probes.back()) continue;
      const Label want = a.map.data()[cell], got = b.map.data()[cell];
      EXPECT_EQ(want ? a.set.at(want).name : "", got ? b.set.at(got).name : "") << f.name << " cell " << cell;
    }
    if (f.name == "cpmap" || f.name == "json") {
      EXPECT_TRUE(b.corrections == a.corrections) << f.name;
      EXPECT_TRUE(b.map == a.map) << f.name;
    }
  }
  EXPECT_GE(tested, 6);
}

TEST(MapCorrections, JsonCarriesTheListWithWrittenLabels) {
  // A never-learnt color before the painted one: labels are renumbered, and the
  // color a correction names is written although it was never learnt.
  ColorModelSet s;
  s.add("denim", {21, 96, 189});
  const Label green = s.add("green", {0, 160, 0});
  s.at(green).stats = GaussStats::fromMoments(300, {110, 105, 100}, {60, 9, 9});
  const Label clutter = s.add("clutter", {9, 9, 9});
  MapBundle a = bundleFromSet(s, {block(clutter, 32, 32, 224), block(0, 112, 104, 100)});
  const nlohmann::json j = nlohmann::json::parse(findColorFormat("json")->encode(a, {}).bytes);
  EXPECT_EQ(j["version"], 2);
  ASSERT_EQ(j["colors"].size(), 2u);
  EXPECT_EQ(j["colors"][0]["name"], "green");
  EXPECT_EQ(j["colors"][1]["name"], "clutter");
  ASSERT_EQ(j["corrections"].size(), 2u);
  EXPECT_EQ(j["corrections"][0]["label"], 2);
  EXPECT_EQ(j["corrections"][1]["label"], 0);
  EXPECT_EQ(j["corrections"][0]["cells"][0], nlohmann::json::parse("[16, 16, 112]"));
  const MapBundle b = mapFromJson(j, "s.json");
  ASSERT_EQ(b.corrections.size(), 2u);
  EXPECT_EQ(b.set.at(b.corrections[0].label).name, "clutter");
  EXPECT_EQ(b.map.data()[cellOf(40, 33, 225)], b.corrections[0].label);
  EXPECT_EQ(b.map.data()[cellOf(112, 104, 100)], 0);
  // Without corrections the file stays version 1, readable by older builds.
  EXPECT_EQ(nlohmann::json::parse(findColorFormat("json")->encode(bundleFromSet(s), {}).bytes)["version"], 1);

  auto bad = j;
  bad["corrections"][1]["label"] = 3;
  EXPECT_EQ(inputErrorOf([&] { mapFromJson(bad, "s.json"); }), "s.json: $.corrections[1].label: 3 is outside 0..2");
  bad = j;
  bad["corrections"][0]["cells"][5][1] = 128;
  EXPECT_EQ(inputErrorOf([&] { mapFromJson(bad, "s.json"); }),
            "s.json: $.corrections[0].cells[5]: 128 is outside 0..127");
  bad = j;
  bad["corrections"][0]["cells"][5] = nlohmann::json::parse("[1, 2]");
  EXPECT_NE(
      inputErrorOf([&] { mapFromJson(bad, "s.json"); }).find("$.corrections[0].cells[5]: expected [iy, icb, icr]"),
      std::string::npos);
  bad = j;
  bad["version"] = 1;
  EXPECT_EQ(inputErrorOf([&] { mapFromJson(bad, "s.json"); }), "s.json: $.corrections: needs version 2");
  bad = j;
  bad["corrections"][0].erase("cells");
  EXPECT_EQ(inputErrorOf([&] { mapFromJson(bad, "s.json"); }), "s.json: $.corrections[0].cells: missing");
}
