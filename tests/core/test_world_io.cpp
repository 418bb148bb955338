// World file parsing, including every error path: each bad input must throw
// InputError naming the file and the JSON path at fault.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/world_io.hpp"

using nlohmann::json;

namespace {

std::string defaultWorldPath() {
  return std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json";
}

json defaultJson() {
  std::ifstream in(defaultWorldPath());
  return json::parse(in);
}

// Expects parseWorld to fail with a message containing every fragment.
void expectError(const json& j, std::vector<std::string> fragments) {
  try {
    cp::parseWorld(j.dump(), "test.json");
    FAIL() << "expected InputError";
  } catch (const cp::InputError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("test.json"), std::string::npos) << msg;
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "missing '" << f << "' in: " << msg;
  }
}

}  // namespace

TEST(WorldIo, LoadsDefaultWorld) {
  cp::World w = cp::loadWorld(defaultWorldPath());
  EXPECT_EQ(w.name, "default");
  EXPECT_DOUBLE_EQ(w.field.length, 4.4);
  EXPECT_DOUBLE_EQ(w.field.width, 2.9);
  ASSERT_EQ(w.schedule.colors.size(), 5u);
  EXPECT_EQ(w.schedule.colors[0], "white");
  int goals = 0, beacons = 0;
  for (const auto& o : w.objects) {
    goals += o.kind == cp::ObjectKind::Goal;
    beacons += o.kind == cp::ObjectKind::Beacon;
    for (const auto& r : o.regions) EXPECT_EQ(w.colors[r.colorIndex].name, r.color);
  }
  EXPECT_EQ(goals, 2);
  EXPECT_EQ(beacons, 4);
  EXPECT_GE(w.illuminations.size(), 5u);
}

TEST(WorldIo, RoundTripsThroughJson) {
  cp::World a = cp::loadWorld(defaultWorldPath());
  cp::World b = cp::parseWorld(cp::worldToJson(a), "roundtrip");
  ASSERT_EQ(a.objects.size(), b.objects.size());
  EXPECT_EQ(cp::worldToJson(a), cp::worldToJson(b));
  for (size_t i = 0; i < a.objects.size(); ++i) {
    ASSERT_EQ(a.objects[i].regions.size(), b.objects[i].regions.size());
    EXPECT_NEAR(a.objects[i].pose.theta, b.objects[i].pose.theta, 1e-12);
  }
}

TEST(WorldIo, SaveIsAtomicAndReloadable) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "chromaplan_world_save";
  fs::remove_all(dir);
  fs::create_directories(dir);
  cp::World w = cp::loadWorld(defaultWorldPath());
  w.objects[0].pose.x = 0.25;
  const std::string path = (dir / "saved.json").string();
  cp::saveWorld(w, path);
  cp::World r = cp::loadWorld(path);
  EXPECT_DOUBLE_EQ(r.objects[0].pose.x, 0.25);
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1) << "temporary file left behind";
  fs::remove_all(dir);
}

TEST(WorldIo, SwappingColorNamesIsMeaningful) {
  cp::World w = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/swapped_pink_blue.json");
  bool pinkGoal = false;
  for (const auto& o : w.objects)
    if (o.kind == cp::ObjectKind::Goal && o.regions[0].color == "pink") pinkGoal = true;
  EXPECT_TRUE(pinkGoal);
}

TEST(WorldIo, RejectsMalformedJson) {
  try {
    cp::parseWorld("{\"colors\": [", "broken.json");
    FAIL();
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos);
  }
}

TEST(WorldIo, RejectsUnreadableFile) {
  EXPECT_THROW(cp::loadWorld("/nonexistent/dir/world.json"), cp::InputError);
}

TEST(WorldIo, RejectsUnknownColorName) {
  json j = defaultJson();
  j["objects"][5]["regions"][0]["color"] = "purple";
  expectError(j, {"$.objects[5].regions[0].color", "unknown color name 'purple'"});
  j = defaultJson();
  j["learn"]["colors"][1] = "mauve";
  expectError(j, {"$.learn.colors[1]", "mauve"});
}

TEST(WorldIo, RejectsBadSizes) {
  for (json bad : {json(0.0), json(-0.2), json("wide"), json(nullptr)}) {
    json j = defaultJson();
    j["objects"][6]["regions"][1]["width"] = bad;
    expectError(j, {"$.objects[6].regions[1].width"});
  }
  // NaN cannot be written in JSON; the nearest is a number that overflows to inf,
  // which must be rejected cleanly rather than loaded as infinity.
  json j = defaultJson();
  j["objects"][6]["regions"][1]["height"] = 12345.5;
  std::string text = j.dump();
  auto pos = text.find("12345.5");
  text.replace(pos, 7, "1e999");
  try {
    cp::parseWorld(text, "test.json");
    FAIL();
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("overflow"), std::string::npos) << e.what();
  }
}

TEST(WorldIo, RejectsObjectOutsideField) {
  json j = defaultJson();
  j["objects"][6]["pose"]["x"] = 7.0;
  expectError(j, {"$.objects[6].pose", "outside the field"});
  j = defaultJson();
  j["start"]["y"] = -4.0;
  expectError(j, {"$.start", "outside"});
}

TEST(WorldIo, RejectsDuplicateIds) {
  json j = defaultJson();
  j["objects"][7]["id"] = j["objects"][6]["id"];
  expectError(j, {"$.objects[7].id", "duplicate object id"});
  j = defaultJson();
  j["colors"][2]["name"] = "white";
  expectError(j, {"$.colors[2].name", "duplicate color name"});
}

TEST(WorldIo, RejectsMissingAndMistypedFields) {
  json j = defaultJson();
  j.erase("start");
  expectError(j, {"$", "'start'"});
  j = defaultJson();
  j["objects"][3]["kind"] = "tree";
  expectError(j, {"$.objects[3].kind", "unknown kind"});
  j = defaultJson();
  j["colors"][0]["reflectance"] = {0.5, 2.0, 0.5};
  expectError(j, {"$.colors[0].reflectance[1]"});
  j = defaultJson();
  j["version"] = 7;
  expectError(j, {"$.version"});
  j = defaultJson();
  j["learn"]["time_limit_s"]["orange"] = 5;
  expectError(j, {"$.learn.time_limit_s.orange"});
  j = defaultJson();
  j["objects"][4]["regions"] = json::array();
  expectError(j, {"$.objects[4].regions", "at least one region"});
}

TEST(WorldIo, RejectsUnknownFields) {
  json j = defaultJson();
  j["objects"][6]["regions"][0]["yaw"] = 30;  // a typo for yaw_deg
  expectError(j, {"$.objects[6].regions[0]", "unknown field 'yaw'"});
  j = defaultJson();
  j["start"]["theta"] = 1;
  expectError(j, {"$.start", "unknown field 'theta'"});
  j = defaultJson();
  j["lights"] = json::array();
  expectError(j, {"$", "unknown field 'lights'"});
}

TEST(WorldIo, EveryBundledWorldLoads) {
  namespace fs = std::filesystem;
  int n = 0;
  for (auto& e : fs::recursive_directory_iterator(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds")) {
    if (e.path().extension() != ".json") continue;
    EXPECT_NO_THROW(cp::loadWorld(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 22);
}
