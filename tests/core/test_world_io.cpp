// World file parsing, including every error path: each bad input must throw
// InputError naming the file and the JSON path at fault.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/read_file.hpp"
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

// Probe finding 5: values that validate accepted but later broke learn (vector max_size,
// null in the results) are refused with their JSON path.
TEST(WorldIo, RejectsValuesOutsideTheDocumentedRanges) {
  struct Case {
    std::function<void(json&)> edit;
    std::vector<std::string> fragments;
  };
  const std::vector<Case> cases = {
      {[](json& j) { j["field"]["length"] = 1e308; }, {"$.field.length", "from 0 to 100"}},
      {[](json& j) { j["field"]["width"] = 100.5; }, {"$.field.width", "from 0 to 100"}},
      {[](json& j) { j["field"]["border"] = 11; }, {"$.field.border"}},
      {[](json& j) { j["field"]["wall_height"] = 1e9; }, {"$.field.wall_height"}},
      {[](json& j) { j["start"]["theta_deg"] = 1e308; }, {"$.start.theta_deg", "an angle in degrees"}},
      {[](json& j) { j["start"]["theta_deg"] = -1000001; }, {"$.start.theta_deg"}},
      {[](json& j) { j["objects"][6]["pose"]["yaw_deg"] = 2e6; }, {"$.objects[6].pose.yaw_deg"}},
      {[](json& j) { j["objects"][6]["regions"][0]["tilt_deg"] = 1e300; }, {"$.objects[6].regions[0].tilt_deg"}},
      {[](json& j) { j["objects"][6]["regions"][0]["yaw_deg"] = -1e7; }, {"$.objects[6].regions[0].yaw_deg"}},
      {[](json& j) { j["learn"]["rotation_threshold_deg"] = 1e20; }, {"$.learn.rotation_threshold_deg"}},
      {[](json& j) { j["learn"]["time_limit_s"] = 1e12; }, {"$.learn.time_limit_s", "a time limit"}},
      {[](json& j) { j["objects"][6]["regions"][0]["width"] = 251; }, {"$.objects[6].regions[0].width"}},
      {[](json& j) { j["objects"][6]["regions"][0]["height"] = 1e100; }, {"$.objects[6].regions[0].height"}},
      {[](json& j) { j["objects"][6]["regions"][0]["offset"][2] = 1e5; }, {"$.objects[6].regions[0].offset[2]"}},
      {[](json& j) { j["objects"][12]["pose"]["x"] = 1e6; }, {"$.objects[12].pose.x", "a coordinate"}},  // clutter
      {[](json& j) { j["illumination"][0]["lights"][0]["position"][0] = -1e4; },
       {"$.illumination[0].lights[0].position[0]"}},
      {[](json& j) { j["illumination"][0]["intensity"] = 1e300; }, {"$.illumination[0].intensity"}},
      {[](json& j) { j["illumination"][0]["ambient"] = 2000; }, {"$.illumination[0].ambient"}},
      {[](json& j) { j["illumination"][0]["gradient"][1] = -1e3; }, {"$.illumination[0].gradient[1]"}},
      {[](json& j) { j["illumination"][0]["lights"][0]["intensity"] = 1e6; },
       {"$.illumination[0].lights[0].intensity"}},
  };
  for (const auto& c : cases) {
    json j = defaultJson();
    c.edit(j);
    expectError(j, c.fragments);
  }
  // The bounds themselves are inside.
  json j = defaultJson();
  j["start"]["theta_deg"] = 1e6;
  j["objects"][6]["pose"]["yaw_deg"] = -1e6;
  j["objects"][12]["pose"]["x"] = 1000;
  EXPECT_NO_THROW(cp::parseWorld(j.dump(), "bounds.json"));
  j = defaultJson();
  j["field"]["length"] = 100;
  j["field"]["width"] = 100;
  EXPECT_NO_THROW(cp::parseWorld(j.dump(), "big_field.json"));
}

TEST(WorldIo, RejectsMoreObjectsThanTheLimit) {
  json j = defaultJson();
  j["objects"] = json::array();
  for (size_t i = 0; i <= cp::WorldLimits::maxObjects; ++i) j["objects"].push_back(json::object());
  expectError(j, {"$.objects", std::to_string(cp::WorldLimits::maxObjects + 1) + " objects, more than the limit"});
  j = defaultJson();
  j["illumination"][0]["lights"] = json::array();
  for (size_t i = 0; i <= cp::WorldLimits::maxLights; ++i)
    j["illumination"][0]["lights"].push_back({{"position", {0, 0, 3}}});
  expectError(j, {"$.illumination[0].lights", "more than the limit"});
}

// Probe finding 8: "version": 1.0000000001 printed "unsupported version 1".
TEST(WorldIo, VersionErrorShowsTheValueAsWritten) {
  try {
    cp::parseWorld(R"({"version": 1.0000000001, "colors": []})", "v.json");
    FAIL() << "accepted";
  } catch (const cp::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("$.version: unsupported version 1.0000000001 "), std::string::npos) << msg;
    EXPECT_NE(msg.find("an integer"), std::string::npos) << msg;
  }
  json j = defaultJson();
  j["version"] = 2;
  expectError(j, {"$.version", "unsupported version 2 "});
  j["version"] = 1.0;
  EXPECT_NO_THROW(cp::parseWorld(j.dump(), "v1.json"));
}

// Probe findings 6 and 8: a directory read as "malformed JSON at byte 1", /dev/zero never returned.
TEST(WorldIo, DirectoriesDevicesAndFifosAreRefusedAtOnce) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(CHROMAPLAN_TEST_BINARY_DIR) / "tmp_world_io_special";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto errorOf = [](const std::string& path) {
    try {
      cp::loadWorld(path);
    } catch (const cp::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(errorOf(dir.string()).find(dir.string() + ": is a directory"), std::string::npos) << errorOf(dir.string());
  EXPECT_NE(errorOf("/dev/zero").find("/dev/zero: is a device"), std::string::npos) << errorOf("/dev/zero");
  const std::string fifo = (dir / "pipe.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(errorOf(fifo).find("is a FIFO"), std::string::npos) << errorOf(fifo);
  // Larger than the cap: a sparse file, refused before anything is read.
  const std::string big = (dir / "big.json").string();
  { std::ofstream(big).put('{'); }
  fs::resize_file(big, cp::kMaxInputFileBytes + 1);
  EXPECT_NE(errorOf(big).find("more than the limit of " + std::to_string(cp::kMaxInputFileBytes) + " bytes"),
            std::string::npos)
      << errorOf(big);
  EXPECT_NE(errorOf((dir / "missing.json").string()).find("does not exist"), std::string::npos);
}
