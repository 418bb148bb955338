// Every format of the color-format registry: export -> import -> export is
// byte-identical, labels survive, and every exported file is read back by an
// independent reader written from the format's documentation (not by our
// decoder): UT Austin Villa .col, CMVision's loadOptions rules, SSL-Vision's
// YUVLUT(4,6,6) blob, the .cpmap layout table, the JSON schema and PNG.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "chromaplan/color/atlas.hpp"
#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/color/synthetic.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"

using namespace cp::color;

namespace {

// What a learning run hands the exporters: five learnt soccer colors, one with
// a space in its name, and a clutter color the run never reached (count 0).
MapBundle learntBundle() {
  ColorModelSet s = soccerModelSet();
  const Label rw = s.add("robot white", {240, 240, 250});
  s.at(rw).stats = GaussStats::fromMoments(500, {180, 140, 110}, {30, 6, 6});
  s.add("denim", {21, 96, 189});
  return bundleFromSet(s);
}

std::string text(const std::vector<uint8_t>& b) {
  return std::string(b.begin(), b.end());
}

// Our label -> name, for comparing maps whose label numbers differ.
std::string nameAt(const MapBundle& b, Label l) {
  return l ? b.set.at(l).name : "";
}

// ---- independent readers ---------------------------------------------------

// UT Austin Villa: table[((y>>1)<<14)|((u>>1)<<7)|(v>>1)] is the color number
// (1 FIELD_GREEN, 2 WHITE, 3 ORANGE, 4 PINK, 5 BLUE, 6 YELLOW, 7 ROBOT_WHITE).
int utNumberOf(const std::string& ourName) {
  static const std::map<std::string, int> k = {{"green", 1}, {"white", 2},  {"orange", 3},      {"pink", 4},
                                               {"blue", 5},  {"yellow", 6}, {"robot white", 7}, {"robot_white", 7}};
  const auto it = k.find(ourName);
  return it == k.end() ? 0 : it->second;
}

// CMVision loadOptions as its documentation and source describe it: a "[name]"
// line selects a section; in [Colors] "(r,g,b) merge expected name" lines add
// a color (name = first word), in [Thresholds] "(y1:y2,u1:u2,v1:v2)" lines set
// bit i over each inclusive range; a line matching nothing (e.g. blank) ends
// the section. A value's class is the lowest bit of y & u & v.
struct CmvisionReader {
  std::vector<std::string> names;
  uint32_t y[256] = {}, u[256] = {}, v[256] = {};
  explicit CmvisionReader(const std::string& file) {
    std::istringstream in(file);
    std::string line;
    enum { kScan, kColors, kThresh } state = kScan;
    int i = 0;
    while (std::getline(in, line)) {
      char str[256];
      if (state == kScan) {
        if (std::sscanf(line.c_str(), "[%255s", str) == 1) {
          if (!std::strcmp(str, "Colors]")) state = kColors, i = 0;
          if (!std::strcmp(str, "Thresholds]")) state = kThresh, i = 0;
        }
      } else if (state == kColors) {
        int r, g, b, e;
        double m;
        const int n = std::sscanf(line.c_str(), "(%d,%d,%d) %lf %d %255s", &r, &g, &b, &m, &e, str);
        if (n == 6) names.push_back(str);
        if (n <= 0) state = kScan;
      } else {
        int a[6];
        const int n = std::sscanf(line.c_str(), "(%d:%d,%d:%d,%d:%d)", &a[0], &a[1], &a[2], &a[3], &a[4], &a[5]);
        if (n == 6) {
          for (int x = a[0]; x <= a[1]; ++x) y[x] |= 1u << i;
          for (int x = a[2]; x <= a[3]; ++x) u[x] |= 1u << i;
          for (int x = a[4]; x <= a[5]; ++x) v[x] |= 1u << i;
          ++i;
        }
        if (n <= 0) state = kScan;
      }
    }
  }
  std::string classify(int yy, int uu, int vv) const {
    const uint32_t m = y[yy] & u[uu] & v[vv];
    return m ? names[static_cast<size_t>(__builtin_ctz(m))] : "";
  }
};

// SSL-Vision: <Var name="LUT Data" type="blob"> holds base64 of 2^17 bytes;
// entry (Y>>4)<<12 | (U>>2)<<6 | V>>2 is the channel.
std::vector<uint8_t> sslBlob(const std::string& xml) {
  const std::string open = "<Var name=\"LUT Data\" type=\"blob\">";
  const size_t a = xml.find(open), b = xml.find("</Var>");
  EXPECT_NE(a, std::string::npos);
  EXPECT_NE(b, std::string::npos);
  std::vector<uint8_t> out;
  uint32_t acc = 0;
  int bits = 0;
  for (size_t i = a + open.size(); i < b; ++i) {
    const char c = xml[i];
    int d = -1;
    if (c >= 'A' && c <= 'Z') d = c - 'A';
    if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
    if (c >= '0' && c <= '9') d = c - '0' + 52;
    if (c == '+') d = 62;
    if (c == '/') d = 63;
    if (d < 0) continue;  // whitespace and '=' padding
    acc = acc << 6 | static_cast<uint32_t>(d);
    bits += 6;
    if (bits >= 8) bits -= 8, out.push_back(static_cast<uint8_t>(acc >> bits));
  }
  return out;
}
int sslChannelOf(const std::string& ourName) {
  static const std::map<std::string, int> k = {{"green", 1}, {"field_green", 1}, {"orange", 2}, {"yellow", 3},
                                               {"blue", 4},  {"pink", 5},        {"cyan", 6},   {"team_green", 7},
                                               {"white", 8}, {"black", 9}};
  const auto it = k.find(ourName);
  return it == k.end() ? 0 : it->second;
}

uint64_t le(const std::vector<uint8_t>& b, size_t at, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= uint64_t{b[at + i]} << (8 * i);
  return v;
}

}  // namespace

TEST(ColorRegistry, EveryFormatHasANameAndRunFilesAreUnique) {
  std::map<std::string, int> names, files;
  for (const ColorFormat& f : colorFormats()) {
    EXPECT_FALSE(f.name.empty());
    EXPECT_FALSE(f.summary.empty()) << f.name;
    EXPECT_TRUE(f.encode || f.decode) << f.name;
    EXPECT_EQ(++names[f.name], 1) << f.name;
    if (!f.runFile.empty()) {
      EXPECT_EQ(++files[f.runFile], 1) << f.runFile;
    }
    EXPECT_EQ(findColorFormat(f.name), &f);
  }
  EXPECT_EQ(findColorFormat("rle"), nullptr);
  EXPECT_NE(findColorFormat("ssl-lut"), nullptr);
}

TEST(ColorRegistry, ExportImportExportIsByteIdentical) {
  const MapBundle a = learntBundle();
  int tested = 0;
  for (const ColorFormat& f : colorFormats()) {
    if (!f.encode || !f.decode) continue;
    const Encoded first = f.encode(a, f.runOptions);
    const Decoded back = f.decode(first.bytes, "mem." + f.name, {});
    EXPECT_TRUE(back.warnings.empty()) << f.name;
    const Encoded second = f.encode(back.bundle, f.runOptions);
    EXPECT_TRUE(first.bytes == second.bytes) << f.name << ": export -> import -> export changed the file";
    ++tested;
  }
  EXPECT_GE(tested, 5);
}

TEST(ColorRegistry, LabelsSurviveTheRoundTrip) {
  const MapBundle a = learntBundle();
  for (const ColorFormat& f : colorFormats()) {
    if (!f.encode || !f.decode || f.name == "ssl-lut") continue;  // SSL channels are a fixed palette
    const Encoded e = f.encode(a, f.runOptions);
    FormatOptions imp;
    for (const std::string& n : e.notes)  // .col: the export says which --names give our labels back
      if (n.rfind("import with --names ", 0) == 0) imp["names"] = n.substr(20, n.find(" to keep") - 20);
    const MapBundle b = f.decode(e.bytes, "mem", imp).bundle;
    for (Label l = 1; l <= 6; ++l) {
      std::string want = a.set.at(l).name;
      if (f.name == "cmvision" && want == "robot white") want = "robot_white";
      EXPECT_EQ(b.set.at(l).name, want) << f.name << " label " << int(l);
    }
  }
}

TEST(ColorRegistry, NeverLearntColorsAreLeftOutAndNeverFail) {
  const MapBundle a = learntBundle();
  EXPECT_FALSE(isLearnt(a, 7));
  EXPECT_TRUE(isLearnt(a, 6));
  // 'denim' has no UT number and no SSL channel, but no cells either: nothing to refuse.
  EXPECT_NO_THROW(findColorFormat("col")->encode(a, {}));
  const std::string cmv = text(findColorFormat("cmvision")->encode(a, {}).bytes);
  EXPECT_EQ(cmv.find("denim"), std::string::npos);
  const Encoded js = findColorFormat("json")->encode(a, {});
  EXPECT_EQ(text(js.bytes).find("denim"), std::string::npos);
  EXPECT_NE(js.notes.at(0).find("never learnt, left out: denim"), std::string::npos);
  const auto all = nlohmann::json::parse(text(findColorFormat("json")->encode(a, {{"include-unlearnt", ""}}).bytes));
  ASSERT_EQ(all["colors"].size(), 7u);
  EXPECT_EQ(all["colors"][6]["name"], "denim");
  EXPECT_EQ(all["colors"][6]["learnt"], false);
  EXPECT_EQ(all["colors"][6]["valid"], false);
  EXPECT_EQ(all["colors"][0]["learnt"], true);
}

TEST(ColorRegistry, ColReadByUtAustinVillaRules) {
  const MapBundle a = learntBundle();
  const std::vector<uint8_t> col = findColorFormat("col")->encode(a, {}).bytes;
  ASSERT_EQ(col.size(), 2097152u);
  for (int y = 0; y < 256; y += 1)
    for (int u = 0; u < 256; u += 3)
      for (int v = 0; v < 256; v += 3)
        ASSERT_EQ(
            col[static_cast<size_t>(y >> 1) << 14 | static_cast<size_t>(u >> 1) << 7 | static_cast<size_t>(v >> 1)],
            utNumberOf(nameAt(a, a.map.lookup(y, u, v))));
}

TEST(ColorRegistry, CmvisionReadByLoadOptionsRules) {
  const MapBundle a = learntBundle();
  const Encoded e = findColorFormat("cmvision")->encode(a, {});
  const std::string file = text(e.bytes);
  EXPECT_NE(file.find("# chromaplan CMVision colors.txt; values: ycbcr-bt601-full"), std::string::npos);
  const CmvisionReader cmv(file);
  ASSERT_EQ(cmv.names.size(), 6u);  // 'denim' never learnt
  EXPECT_EQ(cmv.names[5], "robot_white");
  // Our import agrees with CMVision on all 2^24 values.
  const MapBundle imported = findColorFormat("cmvision")->decode(e.bytes, "c.txt", {}).bundle;
  size_t agreeWithMap = 0, labelled = 0;
  for (int y = 0; y < 256; ++y)
    for (int u = 0; u < 256; ++u)
      for (int v = 0; v < 256; ++v) {
        const std::string c = cmv.classify(y, u, v);
        ASSERT_EQ(c, nameAt(imported, imported.map.lookup(y, u, v))) << y << "," << u << "," << v;
        std::string m = nameAt(a, a.map.lookup(y, u, v));
        if (m == "robot white") m = "robot_white";
        if (c.empty() && m.empty()) continue;
        ++labelled;
        agreeWithMap += c == m;
      }
  // The agreement printed on export is CMVision's own agreement with the map.
  char want[64];
  std::snprintf(want, sizeof want, "agree with the map on %.1f%%", 100.0 * agreeWithMap / labelled);
  bool printed = false;
  for (const std::string& n : e.notes) printed = printed || n.find(want) != std::string::npos;
  EXPECT_TRUE(printed) << want;
}

TEST(ColorRegistry, CmvisionBoxesBeatSigmaBoxes) {
  const MapBundle a = learntBundle();
  auto agreement = [&](const FormatOptions& o) {
    for (const std::string& n : findColorFormat("cmvision")->encode(a, o).notes)
      if (n.find("agree with the map on ") != std::string::npos) return std::stod(n.substr(n.find(" on ") + 4));
    return -1.0;
  };
  const double best = agreement({}), two = agreement({{"sigma", "2"}}), three = agreement({{"sigma", "3"}});
  EXPECT_GT(best, two);
  EXPECT_GT(best, three);
  EXPECT_GT(best, 70.0);
}

TEST(ColorRegistry, CmvisionBoxIsTheBestBoxOfItsCells) {
  // A small irregular color: the exported box must score at least as well
  // (cells of the color minus other cells inside) as every box, by brute force.
  MapBundle b;
  b.set.add("blob", {1, 2, 3});
  const int cells[][3] = {{10, 10, 10}, {10, 11, 10}, {11, 10, 10}, {11, 11, 11}, {12, 12, 12}, {15, 10, 10}};
  for (const auto& c : cells) b.map.cell(c[0], c[1], c[2]) = 1;
  const CmvisionReader cmv(text(findColorFormat("cmvision")->encode(b, {}).bytes));
  auto score = [&](const int lo[3], const int hi[3]) {
    int s = 0;
    for (int y = lo[0]; y <= hi[0]; ++y)
      for (int u = lo[1]; u <= hi[1]; ++u)
        for (int v = lo[2]; v <= hi[2]; ++v) s += b.map.cell(y, u, v) == 1 ? 1 : -1;
    return s;
  };
  int lo[3], hi[3];
  for (int ch = 0; ch < 3; ++ch) {
    const uint32_t* t = ch == 0 ? cmv.y : ch == 1 ? cmv.u : cmv.v;
    lo[ch] = 256, hi[ch] = -1;
    for (int x = 0; x < 256; ++x)
      if (t[x]) lo[ch] = std::min(lo[ch], x / 2), hi[ch] = std::max(hi[ch], x / 2);
  }
  const int got = score(lo, hi);
  int best = -1000;
  for (int y0 = 10; y0 <= 15; ++y0)
    for (int y1 = y0; y1 <= 15; ++y1)
      for (int u0 = 10; u0 <= 12; ++u0)
        for (int u1 = u0; u1 <= 12; ++u1)
          for (int v0 = 10; v0 <= 12; ++v0)
            for (int v1 = v0; v1 <= 12; ++v1) {
              const int l[3] = {y0, u0, v0}, h[3] = {y1, u1, v1};
              best = std::max(best, score(l, h));
            }
  EXPECT_EQ(got, best);
}

TEST(ColorRegistry, SslLutReadBySslVisionRules) {
  const MapBundle a = learntBundle();
  const Encoded e = findColorFormat("ssl-lut")->encode(a, {{"ssl-unmapped", "clear"}});
  const std::string xml = text(e.bytes);
  EXPECT_NE(xml.find("<VarXML>"), std::string::npos);
  EXPECT_NE(xml.find("ycbcr-bt601-full"), std::string::npos);
  const std::vector<uint8_t> lut = sslBlob(xml);
  ASSERT_EQ(lut.size(), 131072u);
  for (size_t i = 65536; i < lut.size(); ++i) ASSERT_EQ(lut[i], 0);
  // Each SSL cell: the channel most of its 32 cells map to; a tie for the most -> 0.
  size_t nonzero = 0;
  for (int y = 0; y < 256; y += 16)
    for (int u = 0; u < 256; u += 4)
      for (int v = 0; v < 256; v += 4) {
        int votes[10] = {};
        for (int dy = 0; dy < 16; dy += 2)
          for (int du = 0; du < 4; du += 2)
            for (int dv = 0; dv < 4; dv += 2) ++votes[sslChannelOf(nameAt(a, a.map.lookup(y + dy, u + du, v + dv)))];
        const int most = *std::max_element(votes, votes + 10);
        int want = 0, holders = 0;
        for (int ch = 0; ch < 10; ++ch)
          if (votes[ch] == most) want = ch, ++holders;
        if (holders > 1) want = 0;
        const uint8_t got =
            lut[static_cast<size_t>(y >> 4) << 12 | static_cast<size_t>(u >> 2) << 6 | static_cast<size_t>(v >> 2)];
        ASSERT_EQ(got, want) << y << "," << u << "," << v;
        nonzero += got != 0;
      }
  EXPECT_GT(nonzero, 20u);
  // The channel option overrides names; a learnt color without a channel is an error unless cleared.
  const std::vector<uint8_t> remapped =
      sslBlob(text(findColorFormat("ssl-lut")->encode(a, {{"ssl-channels", "robot white=9"}}).bytes));
  EXPECT_EQ(remapped[(180 >> 4) << 12 | (140 >> 2) << 6 | (110 >> 2)], 9);
  EXPECT_THROW(findColorFormat("ssl-lut")->encode(a, {}), cp::InputError);
}

TEST(ColorRegistry, CpmapReadByItsLayoutTable) {
  MapBundle a = learntBundle();
  a.corrections = {{3, {5, 9, 200000}}, {0, {7}}};
  applyCorrections(a.corrections, a.map);
  const std::vector<uint8_t> f = findColorFormat("cpmap")->encode(a, {}).bytes;
  ASSERT_EQ(std::memcmp(f.data(), "CPMAP\x1a\n\0", 8), 0);
  EXPECT_EQ(le(f, 8, 2), 4u);
  EXPECT_EQ(f[12], a.set.size());
  const size_t t = le(f, 32, 4);
  EXPECT_EQ(le(f, 36, 4), 2097152u);
  ASSERT_EQ(f.size(), t + 2097152 + 4);
  EXPECT_EQ(le(f, f.size() - 4, 4), cp::crc32(f.data(), f.size() - 4));
  double spread = 0;
  std::memcpy(&spread, &f[48], 8);
  EXPECT_EQ(spread, a.set.params.intensitySpread);
  size_t p = 56;
  for (Label l = 1; l <= a.set.size(); ++l) {
    const size_t len = f[p];
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(&f[p + 1]), len), a.set.at(l).name);
    p += 1 + len + 3 + 1;
    EXPECT_EQ(le(f, p, 8), a.set.at(l).stats.count());
    p += 8 + 48;
  }
  // Version 3 and later: u32 count, then per correction u8 label, 3 reserved bytes, u32 n, n u32 cells.
  ASSERT_EQ(le(f, p, 4), 2u);
  p += 4;
  for (const MapCorrection& c : a.corrections) {
    EXPECT_EQ(f[p], c.label);
    EXPECT_EQ(le(f, p + 1, 3), 0u);
    ASSERT_EQ(le(f, p + 4, 4), c.cells.size());
    p += 8;
    for (uint32_t cell : c.cells) {
      EXPECT_EQ(le(f, p, 4), cell);
      p += 4;
    }
  }
  EXPECT_EQ(p, t);
  EXPECT_EQ(f[t + 200000], 3);
  EXPECT_EQ(f[t + 7], 0);
  EXPECT_EQ(std::memcmp(f.data() + t, a.map.data(), 2097152), 0);
}

TEST(ColorRegistry, JsonAndPngReadByTheirOwnLibraries) {
  const MapBundle a = learntBundle();
  const auto j = nlohmann::json::parse(text(findColorFormat("json")->encode(a, {}).bytes));
  EXPECT_EQ(j["format"], "chromaplan-color-stats");
  EXPECT_EQ(j["version"], 1);
  ASSERT_EQ(j["colors"].size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(j["colors"][i]["label"], i + 1);
    EXPECT_EQ(j["colors"][i]["name"], a.set.at(static_cast<Label>(i + 1)).name);
    EXPECT_EQ(j["colors"][i]["count"], a.set.at(static_cast<Label>(i + 1)).stats.count());
  }
  const std::vector<uint8_t> png = findColorFormat("png")->encode(a, {{"scale", "1"}}).bytes;
  const cv::Mat img = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.size(), renderAtlas(a, 1).size());
  EXPECT_THROW(findColorFormat("png")->encode(a, {{"scale", "9"}}), cp::InputError);
}
