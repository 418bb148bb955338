// `chromaplan eval --shard` / `eval merge` and eval's output checks, run as the real binary.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "cli_test_support.hpp"

namespace fs = std::filesystem;

namespace {

using cp::test::slurp;

const std::string kWorlds = std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/";

fs::path base() {
  return cp::test::scratchDir("tmp_cli_eval");
}
cp::test::CliResult run(const std::string& args) {
  return cp::test::runCli(args, base());
}
std::string q(const fs::path& p) {
  return cp::test::quote(p);
}

// Wall times are the only bytes that differ between two runs of the same sweep:
// each trial keeps the time measured by the process that ran it.
std::string withoutWallTimes(const std::string& json) {
  return std::regex_replace(json, std::regex("\"wall_s\": [-+0-9.eE]+"), "\"wall_s\": 0");
}
// The report's wall times ("12.3 s wall", "12.3 ± 1.0 s wall") likewise.
std::string withoutReportWallTimes(const std::string& md) {
  return std::regex_replace(md, std::regex("[0-9.]+( ± [0-9.]+)? s wall"), "W s wall");
}

// Two worlds, given out of name order, x 3 trials: 6 trials over 4 shards, so one
// shard gets a single trial and the worlds interleave across shards.
const std::string kSweep = q(kWorlds + "home_room.json") + " " + q(kWorlds + "default.json") +
                           " --trials 3 --seed 5 --no-localization --no-baseline --quiet";

TEST(CliEvalShard, ShardThenMergeIsByteIdenticalToOneRunExceptWallTimes) {
  const fs::path all = base() / "all.json", allMd = base() / "all.md";
  ASSERT_EQ(run("eval " + kSweep + " --json " + q(all) + " --report " + q(allMd)).code, 0);
  std::string parts;
  for (int i : {2, 0, 3, 1}) {  // any order
    const fs::path s = base() / ("s" + std::to_string(i) + ".json");
    const auto r = run("eval " + kSweep + " --shard " + std::to_string(i) + "/4 --json " + q(s));
    ASSERT_EQ(r.code, 0) << r.err;
    parts += " " + q(s);
  }
  const fs::path m = base() / "m.json", mMd = base() / "m.md";
  const auto r = run("eval merge" + parts + " --json " + q(m) + " --report " + q(mMd));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string a = slurp(all), b = slurp(m);
  ASSERT_NE(a.find("home_room.json"), std::string::npos);
  EXPECT_LT(a.find("home_room.json"), a.find("default.json")) << "single-run order is the order given";
  EXPECT_EQ(withoutWallTimes(a), withoutWallTimes(b));
  // The plots beside each report are embedded under its own name, and drawn alike.
  const std::regex plotName("\\]\\((all|m)_");
  EXPECT_EQ(std::regex_replace(withoutReportWallTimes(slurp(allMd)), plotName, "](R_"),
            std::regex_replace(withoutReportWallTimes(slurp(mMd)), plotName, "](R_"));
  for (const char* plot : {"_success.png", "_localization.png", "_segmentation_gap.png"}) {
    const fs::path a1 = base() / ("all" + std::string(plot)), m1 = base() / ("m" + std::string(plot));
    ASSERT_TRUE(fs::exists(a1)) << a1;
    EXPECT_EQ(slurp(a1), slurp(m1)) << plot;
    EXPECT_NE(slurp(allMd).find("](all" + std::string(plot) + ")"), std::string::npos) << plot;
    const cv::Mat img = cv::imread(a1.string());
    cv::Scalar mean, sd;
    cv::meanStdDev(img, mean, sd);
    EXPECT_GT(sd[0], 10) << plot << " looks blank";
  }
  EXPECT_NE(slurp(allMd).find("Base seed 5"), std::string::npos) << "the base seed is in the report";
  EXPECT_NE(a.find("\"wall_s\""), std::string::npos);
}

TEST(CliEvalShard, MergeRefusesAnIncompleteDuplicatedOrForeignSet) {
  const fs::path s0 = base() / "s0.json", s1 = base() / "s1.json", other = base() / "other.json";
  ASSERT_EQ(run("eval " + kSweep + " --shard 0/2 --json " + q(s0)).code, 0);
  ASSERT_EQ(run("eval " + kSweep + " --shard 1/2 --json " + q(s1)).code, 0);
  std::string otherSweep = kSweep;
  otherSweep.replace(otherSweep.find("--seed 5"), 8, "--seed 6");
  ASSERT_EQ(run("eval " + otherSweep + " --shard 1/2 --json " + q(other)).code, 0);
  const fs::path m = base() / "m.json";
  auto r = run("eval merge " + q(s0) + " --json " + q(m));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("1/2 missing"), std::string::npos) << r.err;
  r = run("eval merge " + q(s0) + " " + q(s0) + " --json " + q(m));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("also given"), std::string::npos) << r.err;
  r = run("eval merge " + q(s0) + " " + q(other) + " --json " + q(m));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("another sweep"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(m));
  for (const char* bad : {"2/2", "1", "-1/2", "0/0", "a/2", "1/2x"})
    EXPECT_EQ(run("eval " + kSweep + " --shard " + bad + " --json " + q(base() / "x.json")).code, 2) << bad;
}

TEST(CliEvalShard, UnwritableOutputFailsBeforeTheFirstTrial) {
  // The probe's case: a missing directory used to fail with exit 1 after every trial.
  const auto r = run("eval " + q(kWorlds + "default.json") + " --trials 50 --json " + q(base() / "nodir" / "e.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nodir"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("trials"), std::string::npos) << "no trial ran:\n" << r.err;
  const auto r2 = run("eval " + q(kWorlds + "default.json") + " --trials 50 --json " + q(base() / "e.json") +
                      " --report " + q(base() / "nodir" / "e.md"));
  EXPECT_EQ(r2.code, 2);
  EXPECT_FALSE(fs::exists(base() / "e.json"));
}

TEST(CliEvalShard, ProgressLinesGiveAnEta) {
  const auto r = run("eval " + q(kWorlds + "default.json") + " --trials 2 --no-localization --no-baseline --json " +
                     q(base() / "e.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("eval: 1/2 trials, [0-9]+s elapsed, ETA [0-9]+s"))) << r.err;
  EXPECT_NE(r.err.find("eval: 2/2 trials"), std::string::npos) << r.err;
}

// scripts/slurm-eval.sh against a stand-in sbatch that runs each job (every array
// index in turn) at once: the merged result is the unsharded one.
TEST(CliEvalShard, SlurmScriptShardsAndMerges) {
  const fs::path bin = base() / "bin", out = base() / "sweep out";
  fs::create_directories(bin);
  std::ofstream(bin / "sbatch") << R"(#!/usr/bin/env bash
wrap= ; array= ; log=
for a in "$@"; do case "$a" in --wrap=*) wrap=${a#--wrap=};; --array=*) array=${a#--array=};;
  --output=*) log=${a#--output=};; esac; done
if [ -n "$array" ]; then
  for i in $(seq "${array%-*}" "${array#*-}"); do SLURM_ARRAY_TASK_ID=$i bash -c "$wrap" >"${log//%a/$i}" 2>&1 || exit 1; done
else bash -c "$wrap" >"$log" 2>&1 || exit 1; fi
echo 42
)";
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  const std::string sweep =
      q(kWorlds + "default.json") + " " + q(kWorlds + "home_room.json") + " --trials 2 --no-localization --no-baseline";
  const std::string cmd = "PATH=" + q(bin) + ":\"$PATH\" CHROMAPLAN=" + q(CHROMAPLAN_CLI) + " bash " +
                          q(fs::path(CHROMAPLAN_SOURCE_DIR) / "scripts" / "slurm-eval.sh") + " 3 " + q(out) + " " +
                          sweep + " >" + q(base() / "slurm.txt") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(base() / "slurm.txt");
  ASSERT_EQ(run("eval " + sweep + " --quiet --json " + q(base() / "one.json")).code, 0);
  EXPECT_EQ(withoutWallTimes(slurp(out / "eval.json")), withoutWallTimes(slurp(base() / "one.json")));
  EXPECT_TRUE(fs::exists(out / "eval.md"));
  EXPECT_NE(slurp(out / "logs" / "shard-0.out").find("ETA"), std::string::npos) << "progress in the job logs";
}

}  // namespace
