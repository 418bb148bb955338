// Illumination schedules (issue 10, item 4): the world file's "illumination_schedule"
// (round trip, every bad input with its JSON path), the T:NAME[:RAMP] text form and
// the light at a given time.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/illumination_schedule.hpp"
#include "chromaplan/world/world_io.hpp"

using nlohmann::json;

namespace {

json defaultJson() {
  std::ifstream in(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  return json::parse(in);
}

// Expects parseWorld to fail with a message naming the file and containing every fragment.
void expectError(const json& j, const std::vector<std::string>& fragments) {
  try {
    cp::parseWorld(j.dump(), "sched.json");
    FAIL() << "expected InputError for " << j["illumination_schedule"].dump();
  } catch (const cp::InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("sched.json: ", 0), 0u) << msg;
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "missing '" << f << "' in: " << msg;
  }
}

}  // namespace

TEST(IlluminationSchedule, WorldFileRoundTrip) {
  json j = defaultJson();
  j["illumination_schedule"] = {{{"t", 60}, {"preset", "dim"}, {"ramp", 5}}, {{"t", 90.5}, {"preset", "bright_lab"}}};
  const cp::World w = cp::parseWorld(j.dump(), "a.json");
  ASSERT_EQ(w.illuminationSchedule.size(), 2u);
  EXPECT_EQ(w.illuminationSchedule[0].t, 60);
  EXPECT_EQ(w.illuminationSchedule[0].preset, "dim");
  EXPECT_EQ(w.illuminationSchedule[0].ramp, 5);
  EXPECT_EQ(w.illuminationSchedule[1].t, 90.5);
  EXPECT_EQ(w.illuminationSchedule[1].preset, "bright_lab");
  EXPECT_EQ(w.illuminationSchedule[1].ramp, 0);  // default: a step
  // Writing keeps it, and reading the written text gives the same schedule and the same text.
  const std::string text = cp::worldToJson(w);
  const cp::World back = cp::parseWorld(text, "b.json");
  ASSERT_EQ(back.illuminationSchedule.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.illuminationSchedule[i].t, w.illuminationSchedule[i].t);
    EXPECT_EQ(back.illuminationSchedule[i].preset, w.illuminationSchedule[i].preset);
    EXPECT_EQ(back.illuminationSchedule[i].ramp, w.illuminationSchedule[i].ramp);
  }
  EXPECT_EQ(cp::worldToJson(back), text);
  // A world without a schedule writes none.
  const cp::World plain = cp::parseWorld(defaultJson().dump(), "c.json");
  EXPECT_TRUE(plain.illuminationSchedule.empty());
  EXPECT_EQ(cp::worldToJson(plain).find("illumination_schedule"), std::string::npos);
}

TEST(IlluminationSchedule, EveryBadInputNamesItsJsonPath) {
  struct Case {
    json schedule;
    std::vector<std::string> fragments;
  };
  const std::vector<Case> cases = {
      {{{{"t", 60}, {"preset", "dim"}}, {{"t", 80}, {"preset", "x"}}},
       {"$.illumination_schedule[1].preset: unknown preset 'x' (known: lab, bright_lab, dim, warm_venue, gradient)"}},
      {{{{"t", 60}, {"preset", "dim"}}, {{"t", 50}, {"preset", "lab"}}},
       {"$.illumination_schedule[1].t", "times out of order"}},
      {{{{"t", 60}, {"preset", "dim"}}, {{"t", 60}, {"preset", "lab"}}},
       {"$.illumination_schedule[1].t", "times out of order"}},
      {{{{"t", -1}, {"preset", "dim"}}}, {"$.illumination_schedule[0].t", "non-negative"}},
      {{{{"t", 10}, {"preset", "dim"}, {"ramp", -2}}}, {"$.illumination_schedule[0].ramp", "non-negative"}},
      {{{{"t", 60}, {"preset", "dim"}, {"ramp", 5}}, {{"t", 62}, {"preset", "lab"}}},
       {"$.illumination_schedule[0].ramp", "into the next change at 62 s"}},
      {{{{"preset", "dim"}}}, {"$.illumination_schedule[0]", "missing required field 't'"}},
      {{{{"t", 5}}}, {"$.illumination_schedule[0]", "missing required field 'preset'"}},
      {{{{"t", "60"}, {"preset", "dim"}}}, {"$.illumination_schedule[0].t", "expected a number"}},
      {{{{"t", 60}, {"preset", 3}}}, {"$.illumination_schedule[0].preset", "expected a string"}},
      {{{{"t", 60}, {"preset", "dim"}, {"rampe", 1}}}, {"$.illumination_schedule[0]", "unknown field 'rampe'"}},
      {json::object(), {"$.illumination_schedule", "expected an array"}},
  };
  for (const auto& c : cases) {
    json j = defaultJson();
    j["illumination_schedule"] = c.schedule;
    expectError(j, c.fragments);
  }
  // A ramp that ends exactly when the next change begins is fine.
  json j = defaultJson();
  j["illumination_schedule"] = {{{"t", 60}, {"preset", "dim"}, {"ramp", 5}}, {{"t", 65}, {"preset", "lab"}}};
  EXPECT_NO_THROW(cp::parseWorld(j.dump(), "ok.json"));
}

TEST(IlluminationSchedule, TextFormParsesAndRefusesMalformedValues) {
  const cp::IlluminationChange a = cp::parseIlluminationChange("60:dim");
  EXPECT_EQ(a.t, 60);
  EXPECT_EQ(a.preset, "dim");
  EXPECT_EQ(a.ramp, 0);
  const cp::IlluminationChange b = cp::parseIlluminationChange("12.5:warm_venue:3");
  EXPECT_EQ(b.t, 12.5);
  EXPECT_EQ(b.preset, "warm_venue");
  EXPECT_EQ(b.ramp, 3);
  EXPECT_EQ(cp::formatIlluminationChange(a), "60:dim");
  EXPECT_EQ(cp::formatIlluminationSchedule({a, b}), "60:dim,12.5:warm_venue:3");
  const auto both = cp::parseIlluminationSchedule("60:dim,12.5:warm_venue:3");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[1].preset, "warm_venue");
  EXPECT_TRUE(cp::parseIlluminationSchedule("").empty());
  EXPECT_THROW(cp::parseIlluminationSchedule("60:dim,"), cp::InputError);
  for (const char* bad : {"", "60", "dim", "x:dim", "60:", "60:dim:", "60:dim:x", "-1:dim", "60:dim:-2", "60:dim:1:2",
                          "inf:dim", "1e999:dim"})
    EXPECT_THROW(cp::parseIlluminationChange(bad), cp::InputError) << bad;
  try {
    cp::parseIlluminationChange("6O:dim");
  } catch (const cp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'6O:dim'"), std::string::npos) << e.what();
  }
}

TEST(IlluminationSchedule, LightAtFollowsStepsAndRamps) {
  const cp::World w = cp::parseWorld(defaultJson().dump(), "w.json");
  const cp::Illumination& lab = w.illumination("lab");
  const std::vector<cp::IlluminationChange> s = {{10, "dim", 4}, {20, "bright_lab", 0}};
  ASSERT_FALSE(cp::checkIlluminationSchedule(w, s));
  auto at = [&](double t) { return cp::lightAt(w, lab, s, t); };
  EXPECT_EQ(at(0).to->name, "lab");
  EXPECT_EQ(at(9.99).weight, 1);
  EXPECT_EQ(at(10).from->name, "lab");
  EXPECT_EQ(at(10).to->name, "dim");
  EXPECT_DOUBLE_EQ(at(11).weight, 0.25);
  EXPECT_DOUBLE_EQ(at(13).weight, 0.75);
  EXPECT_EQ(cp::describeLight(at(12)), "lab -> dim 50%");
  EXPECT_EQ(at(14).from, at(14).to);
  EXPECT_EQ(at(14).to->name, "dim");
  EXPECT_EQ(at(19.9).to->name, "dim");
  EXPECT_EQ(at(20).to->name, "bright_lab");
  EXPECT_EQ(at(20).from->name, "bright_lab");
  EXPECT_EQ(cp::watchTimeFor(s), 20 + cp::kWatchAfterChange);
  EXPECT_EQ(cp::watchTimeFor({{60, "dim", 5}}), 65 + cp::kWatchAfterChange);
  EXPECT_EQ(cp::watchTimeFor({}), 0);
}
