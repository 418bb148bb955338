// `chromaplan learn` and `chromaplan eval`, run as the real binary.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include "chromaplan/run/run_outputs.hpp"
#include "cli_test_support.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kWorld = std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json";

using Result = cp::test::CliResult;
using cp::test::slurp;

fs::path base() {
  return cp::test::scratchDir("tmp_cli_learn");
}
Result run(const std::string& args) {
  return cp::test::runCli(args, base());
}
std::string q(const fs::path& p) {
  return cp::test::quote(p);
}

// Every file learn promises: the registry's color-map formats plus the run files.
const std::vector<std::string> kPromised = cp::runOutputFiles();

TEST(CliLearn, DefaultWorldWritesEveryPromisedFileAndPrintsPerColorLines) {
  const fs::path out = base() / "out";
  const Result r = run("learn " + q(kWorld) + " --seed 3 --quiet --out " + q(out));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  ASSERT_GE(kPromised.size(), 11u);
  for (const std::string& f : kPromised) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    if (fs::exists(out / f)) {
      EXPECT_GT(fs::file_size(out / f), 0u) << f;
    }
  }
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_TRUE(s.value("success", false));
  EXPECT_EQ(s.value("seed", 0), 3);
  EXPECT_LT(s.value("robot_time_s", 1e9), 120.0);
  EXPECT_FALSE(s.value("color_refinement", true));  // the paper's learning by default
  for (const char* c : {"white", "green", "yellow", "blue", "pink"}) {
    ASSERT_TRUE(s["colors"].contains(c)) << c;
    EXPECT_EQ(s["refinement"][c].value("accepted", -1), 0) << c;
    EXPECT_TRUE(s["colors"][c].value("learnt", false)) << c;
    EXPECT_TRUE(s["colors"][c].value("valid", false)) << c;
    // One line per color in the table on stdout, starting with its name.
    bool line = false;
    std::istringstream in(r.out);
    for (std::string l; std::getline(in, l);)
      if (l.rfind(std::string(c) + " ", 0) == 0 && l.find("yes") != std::string::npos) line = true;
    EXPECT_TRUE(line) << "no result line for " << c << " in:\n" << r.out;
  }
  EXPECT_NE(r.out.find("robot time"), std::string::npos);
  // plan.json is JSON with events; trajectory.csv has a header and rows; report names the world.
  nlohmann::json plan;
  EXPECT_NO_THROW(plan = nlohmann::json::parse(slurp(out / "plan.json")));
  EXPECT_FALSE(plan.empty());
  std::istringstream traj(slurp(out / "trajectory.csv"));
  int rows = 0;
  for (std::string l; std::getline(traj, l);) ++rows;
  EXPECT_GT(rows, 10);
  EXPECT_NE(slurp(out / "report.md").find("default"), std::string::npos);
  // Pictures: the trajectory and one frame per learnt color, not blank, embedded in the report.
  const std::string report = slurp(out / "report.md");
  for (const std::string f : {"trajectory.png", "learnt_white.png", "learnt_green.png", "learnt_yellow.png",
                              "learnt_blue.png", "learnt_pink.png"}) {
    const cv::Mat img = cv::imread((out / f).string());
    ASSERT_FALSE(img.empty()) << f;
    cv::Scalar mean, sd;
    cv::meanStdDev(img, mean, sd);
    EXPECT_GT(sd[0] + sd[1] + sd[2], 30) << f << " looks blank";
    EXPECT_NE(report.find("](" + f + ")"), std::string::npos) << f << " is not embedded in report.md";
  }
  // The log replays to the same map: `chromaplan replay` is not ours to test, but the
  // log must at least be a chromaplan run log.
  EXPECT_GT(fs::file_size(out / "run.cplog"), 1000u);
}

TEST(CliLearn, ColorRefinementCountsItsUpdatesInTheSummary) {
  const fs::path out = base() / "refine";
  const Result r =
      run("learn " + q(kWorld) + " --seed 3 --quiet --no-log --color-refinement --watch 20 --out " + q(out));
  ASSERT_LE(r.code, 1) << r.out << r.err;
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_TRUE(s.value("color_refinement", false));
  int accepted = 0;
  for (const auto& n : s["refinement"]) accepted += n.value("accepted", 0);
  EXPECT_GT(accepted, 0) << s["refinement"].dump();
}

TEST(CliLearn, BadWorldExitsTwoAndCreatesNothing) {
  const fs::path out = base() / "out";
  const fs::path bad = base() / "bad.json";
  std::ofstream(bad) << "{ \"name\": \"broken\", \"colors\": [ ";
  Result r = run("learn " + q(bad) + " --out " + q(out));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(r.err.empty());
  EXPECT_FALSE(fs::exists(out));
  r = run("learn " + q(base() / "missing.json") + " --out " + q(out));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run("learn " + q(kWorld) + " --illumination no_such_light --out " + q(out));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run("learn " + q(kWorld));
  EXPECT_EQ(r.code, 2) << "--out is required";
}

TEST(CliLearn, NonEmptyOutDirNeedsForce) {
  const fs::path out = base() / "out";
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "precious";
  Result r = run("learn " + q(kWorld) + " --quiet --out " + q(out));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("force"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out / "keep.txt"), "precious");
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  // --force replaces only a directory of learn's own files: never a user's file.
  r = run("learn " + q(kWorld) + " --quiet --no-log --force --out " + q(out));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("keep.txt"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out / "keep.txt"), "precious");
  fs::remove(out / "keep.txt");
  r = run("learn " + q(kWorld) + " --quiet --force --out " + q(out));
  EXPECT_EQ(r.code, 0) << r.err;
  r = run("learn " + q(kWorld) + " --quiet --out " + q(out));
  EXPECT_EQ(r.code, 2) << "an earlier run's directory still needs --force";
  r = run("learn " + q(kWorld) + " --quiet --no-log --force --out " + q(out));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out / "run.cplog")) << "--no-log: the old log goes with the old set";
  for (const auto& e : fs::directory_iterator(base()))
    EXPECT_EQ(e.path().filename().string().find(".partial."), std::string::npos) << "staging left behind";
}

// Probe finding 1: `learn --force` over an earlier run, killed with SIGKILL at
// any moment, leaves the earlier set or the new one, never a mixture.
TEST(CliLearn, KilledForceRunLeavesTheOldSetOrTheNew) {
  const fs::path oldRef = base() / "old", newRef = base() / "new";
  ASSERT_EQ(run("learn " + q(kWorld) + " --seed 1 --quiet --out " + q(oldRef)).code, 0);
  // The kill offsets are fractions of how long this very run takes here: fixed offsets
  // missed the commit altogether under ASan on a loaded machine (the run took > 4 s).
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run("learn " + q(kWorld) + " --seed 2 --quiet --out " + q(newRef)).code, 0);
  const double runMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  // Every file but report.md and summary.json (wall times) is deterministic;
  // summary.json names its seed.
  auto setOf = [&](const fs::path& d) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string n = e.path().filename().string();
      if (n == "summary.json")
        files[n] = std::to_string(nlohmann::json::parse(slurp(e.path())).value("seed", 0));
      else if (n != "report.md")
        files[n] = slurp(e.path());
      else
        files[n] = "";
    }
    return files;
  };
  const auto oldSet = setOf(oldRef), newSet = setOf(newRef);
  ASSERT_NE(oldSet, newSet);
  int sawOld = 0, sawNew = 0;
  auto killAt = [&](double f) {
    const int ms = static_cast<int>(f * runMs);
    const fs::path out = base() / ("kill_" + std::to_string(ms));
    fs::copy(oldRef, out);
    const std::string cmd = "'" + std::string(CHROMAPLAN_CLI) + "' learn " + q(kWorld) +
                            " --seed 2 --quiet --force --out " + q(out) + " >/dev/null 2>&1 & pid=$!; sleep " +
                            std::to_string(ms / 1000.0) + "; kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null; true";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    const auto got = setOf(out);
    EXPECT_TRUE(got == oldSet || got == newSet) << "mixed set after a kill at " << ms << " ms";
    sawOld += got == oldSet;
    sawNew += got == newSet;
  };
  // Up to the end of the run (staging, then the swap near the end), and past it.
  for (double f : {0.0, 0.02, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 1.0, 3.0}) killAt(f);
  // The offsets are fractions of a run timed a moment ago; when the machine's load has grown
  // since, even 3x may land before the commit. Wait longer until one kill lands after it, so that
  // a change of load cannot fail the test, but a run that never commits still does.
  for (double f = 6.0; sawNew == 0 && f <= 48.0; f *= 2.0) killAt(f);
  EXPECT_GT(sawOld, 0) << "no kill landed before the commit";
  EXPECT_GT(sawNew, 0) << "no run finished";
}

TEST(CliLearn, ColorWithNoRegionIsReportedWithExitOneAndTheMapIsStillWritten) {
  nlohmann::json w = nlohmann::json::parse(slurp(kWorld));
  w["colors"].push_back({{"name", "purple"}, {"reflectance", {0.4, 0.1, 0.5}}, {"display", {128, 0, 128}}});
  w["learn"]["colors"].push_back("purple");
  w["learn"]["time_limit_s"]["purple"] = 30;
  const fs::path world = base() / "purple.json", out = base() / "out";
  std::ofstream(world) << w.dump(2);
  const Result r = run("learn " + q(world) + " --quiet --out " + q(out));
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("purple"), std::string::npos) << "stderr must name the color:\n" << r.err;
  EXPECT_TRUE(fs::exists(out / "colormap.cpmap"));
  EXPECT_TRUE(fs::exists(out / "colors.txt"));
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_FALSE(s.value("success", true));
  ASSERT_TRUE(s["colors"].contains("purple"));
  EXPECT_FALSE(s["colors"]["purple"].value("learnt", true));
  const std::string why = s["colors"]["purple"].value("note", "");
  EXPECT_FALSE(why.empty()) << "the summary says why purple was not learnt";
  std::printf("  purple: %s\n", why.c_str());
  // Every other color is still learnt.
  for (const char* c : {"white", "green", "yellow", "blue", "pink"})
    EXPECT_TRUE(s["colors"][c].value("learnt", false)) << c;
}

// ------------------------------------------------------------------ eval ---

const std::string kEvalSmall = " --no-localization --no-baseline --quiet";

nlohmann::json results(const fs::path& json) {
  nlohmann::json j = nlohmann::json::parse(slurp(json));
  nlohmann::json r = j.at("results");
  for (auto& t : r) t.erase("wall_s");  // the only field that may differ between runs
  std::sort(r.begin(), r.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return std::make_tuple(a.value("world_path", ""), a.value("illumination", ""), a.value("trial", 0)) <
           std::make_tuple(b.value("world_path", ""), b.value("illumination", ""), b.value("trial", 0));
  });
  return r;
}

TEST(CliEval, OneTrialWritesResultsAndAReportBesideThePaper) {
  const fs::path json = base() / "eval.json", md = base() / "eval.md";
  const Result r =
      run("eval " + q(kWorld) + " --trials 1 --no-localization --quiet --json " + q(json) + " --report " + q(md));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  ASSERT_TRUE(j.contains("results"));
  ASSERT_EQ(j["results"].size(), 1u);
  const auto& t = j["results"][0];
  EXPECT_EQ(t.value("world", ""), "default");
  EXPECT_EQ(t.value("trial", -1), 0);
  EXPECT_TRUE(t.value("self_certified", false));
  // --no-localization scores nothing, so no trial can pass the ground-truth check.
  EXPECT_EQ(t.value("check", ""), "not scored");
  EXPECT_FALSE(t.value("success", true));
  EXPECT_TRUE(t.value("ran_no_recovery", false)) << "baseline without recovery runs unless --no-baseline";
  const std::string rep = slurp(md);
  EXPECT_NE(rep.find("90.0"), std::string::npos) << "the paper's 90.0% success beside ours";
  EXPECT_NE(rep.find("default"), std::string::npos);
  EXPECT_NE(r.out.find("90.0"), std::string::npos) << "the report is printed too";
  // Refuses to overwrite without --force.
  EXPECT_EQ(run("eval " + q(kWorld) + " --trials 1" + kEvalSmall + " --json " + q(json) + " --report " + q(md)).code,
            2);
}

TEST(CliEval, ShardsMergeToTheUnshardedResults) {
  const fs::path all = base() / "all.json", s0 = base() / "s0.json", s1 = base() / "s1.json", m = base() / "m.json";
  const std::string w = q(kWorld) + " --trials 2 --seed 7" + kEvalSmall;
  ASSERT_EQ(run("eval " + w + " --json " + q(all) + " --report " + q(base() / "all.md")).code, 0);
  ASSERT_EQ(run("eval " + w + " --shard 0/2 --json " + q(s0) + " --report " + q(base() / "s0.md")).code, 0);
  ASSERT_EQ(run("eval " + w + " --shard 1/2 --json " + q(s1) + " --report " + q(base() / "s1.md")).code, 0);
  EXPECT_EQ(results(s0).size(), 1u);
  EXPECT_EQ(results(s1).size(), 1u);
  const Result r =
      run("eval merge " + q(s0) + " " + q(s1) + " --quiet --json " + q(m) + " --report " + q(base() / "m.md"));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json a = results(all), b = results(m);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a, b) << "unsharded:\n" << a.dump(1) << "\nmerged:\n" << b.dump(1);
  // KNOWN BUG (reported; kept failing on purpose): `eval merge` writes the metadata of
  // a default EvalOptions, not of the merged files: trials_per_world is
  // max(10, files' value) = 10 instead of 2 (cmd_eval.cpp starts from opt.trials = 10),
  // and base_seed is 1 instead of the shards' 7. The results and report are right.
  const nlohmann::json mj = nlohmann::json::parse(slurp(m)), aj = nlohmann::json::parse(slurp(all));
  EXPECT_EQ(mj.value("trials_per_world", 0), aj.value("trials_per_world", -1)) << "merged trials_per_world";
  EXPECT_EQ(mj.value("base_seed", uint64_t{0}), aj.value("base_seed", uint64_t{1})) << "merged base_seed";
  // Bad shard specs are usage errors.
  EXPECT_EQ(run("eval " + w + " --shard 2/2 --json " + q(base() / "x.json") + " --report " + q(base() / "x.md")).code,
            2);
  EXPECT_EQ(run("eval " + w + " --shard 1 --json " + q(base() / "x.json") + " --report " + q(base() / "x.md")).code, 2);
}

TEST(CliEval, JobCountDoesNotChangeTheResults) {
  const fs::path j1 = base() / "j1.json", j2 = base() / "j2.json";
  const std::string w = q(kWorld) + " --trials 2" + kEvalSmall;
  ASSERT_EQ(run("eval " + w + " --jobs 1 --json " + q(j1) + " --report " + q(base() / "j1.md")).code, 0);
  ASSERT_EQ(run("eval " + w + " --jobs 2 --json " + q(j2) + " --report " + q(base() / "j2.md")).code, 0);
  const nlohmann::json a = results(j1), b = results(j2);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a, b);
  // The two trials have different seeds.
  EXPECT_NE(a[0].value("seed", uint64_t{0}), a[1].value("seed", uint64_t{0}));
}

}  // namespace
