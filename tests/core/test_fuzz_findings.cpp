// Regression tests for what the fuzz targets (tests/fuzz, docs/fuzzing.md) found; the
// inputs themselves are replayed by the `fuzz` label from tests/data/fuzz/.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/stats_json.hpp"
#include "chromaplan/color/synthetic.hpp"
#include "chromaplan/stream/run_log.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/world_io.hpp"

using namespace cp::color;

namespace {

// Expects f() to throw an InputError whose message contains `part`.
template <class F>
void expectInputError(F&& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one containing: " << part;
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

nlohmann::json oneColorStats() {
  return nlohmann::json::parse(R"({"format":"chromaplan-color-stats","version":1,"color_space":"ycbcr-bt601-full",
    "unknown_bound":9,"variance_floor":4,"colors":[{"label":1,"name":"pink","display":[255,105,180],"count":10,
    "mean":[140,120,160],"variance":[20,5,5]}]})");
}

}  // namespace

TEST(FuzzFindings, StatsJsonCountMustFitUint64) {
  auto j = oneColorStats();
  ASSERT_EQ(statsFromJson(j, "s.json").at(1).stats.count(), 10u);
  j["colors"][0]["count"] = 1e20;  // was a float-to-integer overflow (UB)
  expectInputError([&] { statsFromJson(j, "s.json"); }, "s.json: $.colors[0].count");
  j["colors"][0]["count"] = 0x1p64;
  expectInputError([&] { statsFromJson(j, "s.json"); }, "s.json: $.colors[0].count");
}

TEST(FuzzFindings, StatsJsonFlagsMustBeBooleans) {
  for (const char* key : {"enabled", "valid"}) {
    SCOPED_TRACE(key);
    auto j = oneColorStats();
    j["colors"][0][key] = "yes";  // was a raw nlohmann::json::type_error
    expectInputError([&] { statsFromJson(j, "s.json"); }, std::string("$.colors[0].") + key);
    j["colors"][0][key] = false;
    EXPECT_FALSE(key == std::string("enabled") ? statsFromJson(j, "s.json").at(1).enabled
                                               : statsFromJson(j, "s.json").at(1).valid);
  }
}

TEST(FuzzFindings, StatsJsonVarianceTimesCountStaysFinite) {
  auto j = oneColorStats();
  j["colors"][0]["variance"][0] = 1e308;  // count * variance overflowed: the set wrote back null
  expectInputError([&] { statsFromJson(j, "s.json"); }, "variance Y = ");
}

TEST(FuzzFindings, CpmapVarianceTimesCountStaysFinite) {
  ColorModelSet s = soccerModelSet();
  s.at(1).stats = GaussStats::fromMoments(2, {100, 120, 130}, {1e300, 4, 4});
  std::vector<uint8_t> bytes = encodeCpmap(bundleFromSet(s));
  // Patch the first color's Y variance to 1e308 (finite alone, infinite times the count).
  const double big = 1e308;
  const size_t at = 48 + 1 + s.at(1).name.size() + 4 + 8 + 24;
  std::memcpy(bytes.data() + at, &big, 8);
  const uint32_t crc = cp::crc32(bytes.data(), bytes.size() - 4);
  for (int i = 0; i < 4; ++i) bytes[bytes.size() - 4 + i] = static_cast<uint8_t>(crc >> (8 * i));
  expectInputError([&] { decodeCpmap(bytes, "v.cpmap"); }, "v.cpmap: color 1");
}

TEST(FuzzFindings, RunLogImageSizeCheckedBeforeAllocation) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / "tmp_fuzz_findings";
  fs::create_directories(dir);
  const std::string path = (dir / "big.cplog").string();
  {
    cp::RunLogWriter w(path, cp::RunLogMetadata{});
    cp::Frame f;
    f.image = cv::Mat(3, 4, CV_8UC3, cv::Scalar(1, 2, 3));
    w.writeFrame(f);
    w.close();
  }
  std::ifstream in(path, std::ios::binary);
  std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)), {});
  in.close();
  // The frame record follows the header; its image header (rows, cols, type) follows 84 payload bytes.
  uint64_t mlen = 0;
  std::memcpy(&mlen, b.data() + 16, 8);
  const size_t payload = 24 + mlen + 4 + 16, image = payload + 84;
  const int32_t claim[3] = {65536, 65536, CV_64FC4};  // 128 GiB, with the 36 bytes of the 4x3 image
  std::memcpy(b.data() + image, claim, sizeof claim);
  uint64_t len = 0;
  std::memcpy(&len, b.data() + payload - 8, 8);
  const uint32_t crc = cp::crc32(b.data() + payload, len);
  std::memcpy(b.data() + payload + len, &crc, 4);
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), b.size());

  cp::RunLogReader r(path);
  cp::LogRecord rec;
  expectInputError([&] { r.next(rec); }, "record 0 (byte offset " + std::to_string(payload - 16) +
                                             "): image: byte count 36 does not match 65536x65536");
}

TEST(FuzzFindings, RunLogIntrinsicsSizeIsAnIntegerInRange) {
  nlohmann::json j = cp::metadataToJson(cp::RunLogMetadata{});
  EXPECT_EQ(cp::metadataFromJson(j, "m.cplog").intrinsics.width, 208);
  for (double bad : {1e308, -1.0, 65537.0, 2.5}) {
    SCOPED_TRACE(bad);
    j["intrinsics"]["width"] = bad;  // 1e308 was a float-to-integer overflow (UB)
    expectInputError([&] { cp::metadataFromJson(j, "m.cplog"); }, "'intrinsics.width' must be an integer");
  }
}

TEST(FuzzFindings, WorldAnglesAreBounded) {
  const std::string text = cp::readFileText(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  auto j = nlohmann::json::parse(text);
  const cp::World w = cp::parseWorld(cp::worldToJson(cp::parseWorld(text, "default.json")), "again.json");
  EXPECT_EQ(w.objects.size(), j["objects"].size());
  j["start"]["theta_deg"] = 1e308;  // loaded, but worldToJson wrote null: the saved world did not load
  expectInputError([&] { cp::parseWorld(j.dump(), "w.json"); }, "w.json: $.start.theta_deg: expected an angle");
  j["start"]["theta_deg"] = -1e6;  // the bound itself is accepted and survives the round trip
  EXPECT_NO_THROW(cp::parseWorld(cp::worldToJson(cp::parseWorld(j.dump(), "w.json")), "again.json"));
  j["objects"][0]["pose"]["yaw_deg"] = 2e6;
  expectInputError([&] { cp::parseWorld(j.dump(), "w.json"); }, "$.objects[0].pose.yaw_deg");
}
