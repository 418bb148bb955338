// `--illumination-change` and `--watch` on learn, eval and simulate, run as the real
// binary: bad values exit 2 naming the option and the value; a change shows in the
// outputs (learn's summary.json and report.md, simulate's summary and log).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "chromaplan/run/learning_run.hpp"
#include "chromaplan/stream/log_source.hpp"
#include "chromaplan/world/world_io.hpp"
#include "cli_test_support.hpp"

namespace {

namespace fs = std::filesystem;
using cp::test::quote;

const std::string kWorld = quote(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");

fs::path base() {
  return cp::test::scratchDir("tmp_cli_light");
}
cp::test::CliResult run(const std::string& args) {
  return cp::test::runCli(args, base());
}

}  // namespace

TEST(CliLightChange, BadValuesExit2NamingTheOptionAndTheValue) {
  struct Case {
    std::string args, fragment;
  };
  const std::string out = " --out " + quote(base() / "o");
  const std::string json = " --json " + quote(base() / "e.json");
  const std::vector<Case> cases = {
      {"learn " + kWorld + out + " --illumination-change 60:candle",
       "--illumination-change '60:candle': unknown preset 'candle' (known: lab"},
      {"learn " + kWorld + out + " --illumination-change 60", "--illumination-change '60':"},
      {"learn " + kWorld + out + " --illumination-change x:dim",
       "--illumination-change 'x:dim': time 'x' is not a number"},
      {"learn " + kWorld + out + " --illumination-change 60:dim:-1",
       "--illumination-change '60:dim:-1': ramp -1 is negative"},
      {"learn " + kWorld + out + " --illumination-change 60:dim --illumination-change 30:lab",
       "--illumination-change '30:lab': times out of order"},
      {"learn " + kWorld + out + " --illumination-change 60:dim:10 --illumination-change 65:lab",
       "--illumination-change '60:dim:10': the ramp runs to 70 s, into the next change at 65 s"},
      {"learn " + kWorld + out + " --watch -1", "--watch '-1'"},
      {"learn " + kWorld + out + " --camera x --camera-pose 0,0,0.5,0,0,0 --illumination-change 5:dim",
       "do not go with --camera"},
      {"learn " + kWorld + out + " --watch soon", "--watch 'soon'"},
      {"eval " + kWorld + json + " --illumination-change 60:nope", "--illumination-change '60:nope': unknown preset"},
      {"eval " + kWorld + json + " --watch x", "--watch 'x'"},
      {"simulate " + kWorld + out + " --illumination-change -5:dim",
       "--illumination-change '-5:dim': time -5 is negative"},
  };
  for (const auto& c : cases) {
    const auto r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.fragment), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(base() / "o")) << "nothing is written for bad input";
  EXPECT_FALSE(fs::exists(base() / "e.json"));
}

TEST(CliLightChange, LearnReportsTheChangeAndWatchesPastIt) {
  const fs::path out = base() / "run";
  const auto r =
      run("learn " + kWorld + " --out " + quote(out) + " --illumination-change 2:dim:1 --max-time 6 --quiet");
  ASSERT_NE(r.code, 2) << r.err;  // 1: the short budget leaves colors unlearnt
  const auto s = nlohmann::json::parse(cp::test::slurp(out / "summary.json"));
  EXPECT_EQ(s.at("watch_s").get<double>(), 2 + 1 + 30);  // the change's end + 30 s
  ASSERT_EQ(s.at("illumination_schedule").size(), 1u);
  EXPECT_EQ(s["illumination_schedule"][0].at("preset"), "dim");
  ASSERT_EQ(s.at("light_changes").size(), 1u);
  EXPECT_EQ(s["light_changes"][0].at("t").get<double>(), 2);
  EXPECT_TRUE(s["light_changes"][0].contains("detection_delay_s"));
  EXPECT_TRUE(s["light_changes"][0].contains("relearning_time_s"));
  EXPECT_TRUE(s.at("relearns").is_array());
  EXPECT_TRUE(s.at("false_alarms").is_number());
  const std::string md = cp::test::slurp(out / "report.md");
  EXPECT_NE(md.find("then changes 2:dim:1"), std::string::npos);
  EXPECT_NE(md.find("## Light changes"), std::string::npos);
  EXPECT_NE(md.find("detection delay (s)"), std::string::npos);
  // The log tells a replay which light its frames had.
  cp::LogSource log((out / "run.cplog").string());
  EXPECT_EQ(log.metadata().extra.at("illumination_schedule").get<std::string>(), "2:dim:1");
  const cp::LearnRunResult replay = cp::replayLearning(
      cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json"), (out / "run.cplog").string());
  EXPECT_EQ(replay.lightChanges, std::vector<double>{2});
  // --watch overrides the watch; without a change nothing about light is listed as changing.
  const fs::path out2 = base() / "run2";
  const auto r2 = run("learn " + kWorld + " --out " + quote(out2) + " --watch 7 --max-time 3 --quiet");
  ASSERT_NE(r2.code, 2) << r2.err;
  const auto s2 = nlohmann::json::parse(cp::test::slurp(out2 / "summary.json"));
  EXPECT_EQ(s2.at("watch_s").get<double>(), 7);
  EXPECT_TRUE(s2.at("light_changes").empty());
}

TEST(CliLightChange, SimulateRendersTheChange) {
  const fs::path out = base() / "sim";
  const auto r = run("simulate " + kWorld + " --out " + quote(out) + " --frames 40 --illumination-change 0.5:dim");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = nlohmann::json::parse(cp::test::slurp(out / "summary.json"));
  EXPECT_EQ(s.at("illumination"), "lab");
  EXPECT_EQ(s.at("illumination_schedule"), "0.5:dim");
  EXPECT_EQ(s.at("final_light"), "dim");
}
