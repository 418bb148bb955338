// eval under a change of light (issue 10, item 4): every trial gets the schedule, the
// maps are scored under the final light, and the trial records the true changes and
// the planner's relearn episodes through JSON, shards and the report. These tests do
// not depend on the planner detecting anything: they check the plumbing and that the
// light really changed.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "chromaplan/eval/eval_shard.hpp"
#include "chromaplan/eval/evaluation.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/world_io.hpp"

using namespace cp;

namespace {

const std::string kWorld = std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json";

// A short trial: no drives, no baseline run, 6 s of robot time.
EvalOptions shortOptions() {
  EvalOptions o;
  o.trials = 1;
  o.withoutRecovery = false;
  o.measureLocalization = false;
  o.run.maxRobotTime = 6;
  o.watchTime = 0;
  return o;
}

double meanYOfFirstFrame(const World& w, const LearnRunOptions& run) {
  SimSource src(w, run.sim);
  Frame f;
  src.next(f);
  return cv::mean(f.image)[0];
}

}  // namespace

TEST(EvalLightChange, TrialRecordsTheChangeAndScoresUnderTheNewLight) {
  const World w = loadWorld(kWorld);
  EvalOptions o = shortOptions();
  o.illuminationChanges = std::vector<IlluminationChange>{{2, "dim", 0}};
  const TrialResult t = runTrial(w, kWorld, 0, 42, o);
  ASSERT_EQ(t.illuminationSchedule.size(), 1u);
  EXPECT_EQ(t.illuminationSchedule[0].preset, "dim");
  ASSERT_EQ(t.lightChanges.size(), 1u);
  EXPECT_DOUBLE_EQ(t.lightChanges[0], 2);
  EXPECT_EQ(t.illumination, "lab");
  EXPECT_EQ(t.finalIllumination, "dim");
  EXPECT_EQ(t.watchTime, 0);

  // Round trip through the results file.
  const auto back = trialsFromJson(trialsToJson({t}, o), "r.json");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].finalIllumination, "dim");
  ASSERT_EQ(back[0].lightChanges.size(), 1u);
  EXPECT_DOUBLE_EQ(back[0].lightChanges[0], 2);
  ASSERT_EQ(back[0].illuminationSchedule.size(), 1u);
  EXPECT_EQ(back[0].illuminationSchedule[0].preset, "dim");
  EXPECT_EQ(back[0].relearns.size(), t.relearns.size());

  const std::string md = evaluationReport({t}, o);
  EXPECT_NE(md.find("default / lab, then 2:dim"), std::string::npos);
  EXPECT_NE(md.find("## Changes of light"), std::string::npos);
  EXPECT_NE(md.find("| change detected |"), std::string::npos);
  EXPECT_NE(md.find("detection delay (median)"), std::string::npos);
  EXPECT_NE(md.find("relearning time (median)"), std::string::npos);
  EXPECT_NE(md.find("every color relearnt and valid"), std::string::npos);
  EXPECT_NE(md.find("seg HLabel (final light)"), std::string::npos);
  EXPECT_NE(md.find("detected in <= 5 s"), std::string::npos);
}

TEST(EvalLightChange, ScoringViewsAreRenderedUnderTheFinalLight) {
  const World w = loadWorld(kWorld);
  LearnRunOptions run;
  run.sim.seed = 9;
  run.sim.illumination = "lab";
  const std::vector<IlluminationChange> schedule = {{60, "warm_venue", 0}, {90, "dim", 5}};
  run.sim.illuminationSchedule = schedule;
  const LearnRunOptions scoring = scoringRunOptions(w, run, schedule);
  EXPECT_EQ(scoring.sim.illumination, "dim");
  ASSERT_TRUE(scoring.sim.illuminationSchedule.has_value());
  EXPECT_TRUE(scoring.sim.illuminationSchedule->empty());
  // The first frame of a drive is already under dim, not under lab.
  EXPECT_LT(meanYOfFirstFrame(w, scoring), meanYOfFirstFrame(w, run) - 15);
  // Without a schedule nothing changes (the default preset's name is filled in).
  const LearnRunOptions same = scoringRunOptions(w, LearnRunOptions{}, {});
  EXPECT_EQ(same.sim.illumination, "lab");
}

TEST(EvalLightChange, WatchingWithoutAChangeReportsFalseAlarms) {
  const World w = loadWorld(kWorld);
  EvalOptions o = shortOptions();
  o.watchTime = 5;
  const TrialResult t = runTrial(w, kWorld, 0, 43, o);
  EXPECT_TRUE(t.illuminationSchedule.empty());
  EXPECT_TRUE(t.lightChanges.empty());
  EXPECT_EQ(t.finalIllumination, "lab");
  EXPECT_EQ(t.watchTime, 5);
  const std::string md = evaluationReport({t}, o);
  EXPECT_NE(md.find("no false alarm (relearning without a change)"), std::string::npos);
  EXPECT_NE(md.find("false alarms |"), std::string::npos);
  // A trial that relearnt without a change counts as a false alarm.
  TrialResult alarm = t;
  RelearnEpisode e;
  e.detectedAt = 3;
  alarm.relearns.push_back(e);
  EXPECT_NE(evaluationReport({alarm}, o).find("| 1 of 1 trials | **not met** |"), std::string::npos);
  // Without a watch or a change there is no such section.
  EXPECT_EQ(evaluationReport({TrialResult{}}, EvalOptions{}).find("## Changes of light"), std::string::npos);
}

TEST(EvalLightChange, ShardsCarryTheScheduleAndTheWatch) {
  EvalOptions o;
  o.trials = 2;
  o.shardCount = 2;
  o.illuminationChanges = std::vector<IlluminationChange>{{60, "dim", 5}};
  o.watchTime = 40;
  std::vector<ShardFile> files;
  for (int i = 0; i < 2; ++i) {
    o.shardIndex = i;
    TrialResult t;
    t.world = "default";
    t.worldPath = kWorld;
    t.trial = i;
    t.illuminationSchedule = *o.illuminationChanges;
    t.lightChanges = {60};
    files.push_back({"s" + std::to_string(i) + ".json", shardResultsToJson({t}, o, {kWorld})});
  }
  const MergedResults m = mergeShards(files);
  ASSERT_TRUE(m.options.illuminationChanges.has_value());
  ASSERT_EQ(m.options.illuminationChanges->size(), 1u);
  EXPECT_EQ((*m.options.illuminationChanges)[0].preset, "dim");
  EXPECT_EQ((*m.options.illuminationChanges)[0].ramp, 5);
  ASSERT_TRUE(m.options.watchTime.has_value());
  EXPECT_EQ(*m.options.watchTime, 40);
  ASSERT_EQ(m.trials.size(), 2u);
  EXPECT_EQ(m.trials[1].lightChanges, std::vector<double>{60});
  // A shard of a sweep with another schedule does not merge.
  o.shardIndex = 1;
  o.illuminationChanges = std::vector<IlluminationChange>{{60, "warm_venue", 0}};
  files[1].json = shardResultsToJson({m.trials[1]}, o, {kWorld});
  EXPECT_THROW(mergeShards(files), InputError);
}
