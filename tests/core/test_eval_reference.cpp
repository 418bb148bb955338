// The reviewer's evaluation: per-color scores, the ground-truth check, the
// HLabel lookup-table reference, the views it is built from, failure
// categories, honesty checks and the results file.
#include <gtest/gtest.h>

#include <map>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/eval/eval_views.hpp"
#include "chromaplan/eval/evaluation.hpp"
#include "chromaplan/eval/hlabel_map.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp {
namespace {

World defaultWorld() {
  return loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

color::Label labelOf(const World& w, const std::string& name) {
  return static_cast<color::Label>(w.colorIndex(name) + 1);
}

// One frame: `n` pixels of each (YCbCr, truth) pair, in a single row, all scored.
DriveFrame frameOf(const std::vector<std::pair<cv::Vec3b, color::Label>>& kinds, int n) {
  DriveFrame f;
  f.image = cv::Mat(1, n * static_cast<int>(kinds.size()), CV_8UC3);
  f.labels = cv::Mat(f.image.size(), CV_8UC1);
  f.roi = cv::Mat(f.image.size(), CV_8UC1, cv::Scalar(255));
  for (size_t k = 0; k < kinds.size(); ++k)
    for (int i = 0; i < n; ++i) {
      f.image.at<cv::Vec3b>(0, static_cast<int>(k) * n + i) = kinds[k].first;
      f.labels.at<uint8_t>(0, static_cast<int>(k) * n + i) = kinds[k].second;
    }
  return f;
}

const ColorScore& scoreOf(const MapScore& m, const std::string& name) {
  for (const auto& c : m.colors)
    if (c.color == name) return c;
  throw std::runtime_error("no color " + name);
}

TEST(EvalMapScore, KnownLutGivesKnownRecallAndPrecision) {
  const World w = defaultWorld();
  const color::Label green = labelOf(w, "green"), white = labelOf(w, "white"), yellow = labelOf(w, "yellow");
  const cv::Vec3b pg(80, 110, 100), pw(200, 128, 128), py(150, 60, 170), pbg(90, 130, 140);
  color::ColorMap map;
  map.cell(pg[0] >> 1, pg[1] >> 1, pg[2] >> 1) = green;
  map.cell(pw[0] >> 1, pw[1] >> 1, pw[2] >> 1) = white;
  map.cell(pbg[0] >> 1, pbg[1] >> 1, pbg[2] >> 1) = yellow;  // background the map wrongly calls yellow
  // 100 px each: green, white, yellow (left unknown by the map), background.
  std::vector<DriveFrame> frames = {frameOf({{pg, green}, {pw, white}, {py, yellow}, {pbg, 0}}, 100)};
  // A yellow-truth pixel the map calls white, and one outside the ROI that must not count.
  frames.push_back(frameOf({{pw, yellow}, {pg, white}}, 10));
  frames.back().roi.colRange(10, 20).setTo(0);
  const MapScore s = scoreMap(w, map, frames);
  EXPECT_EQ(s.pixels, 410);
  EXPECT_EQ(s.correct, 200);  // green and white
  EXPECT_DOUBLE_EQ(scoreOf(s, "green").recall(), 1.0);
  EXPECT_DOUBLE_EQ(scoreOf(s, "green").precision(), 1.0);
  EXPECT_DOUBLE_EQ(scoreOf(s, "white").precision(), 100.0 / 110);
  EXPECT_EQ(scoreOf(s, "yellow").truth, 110);
  EXPECT_DOUBLE_EQ(scoreOf(s, "yellow").recall(), 0.0);
  EXPECT_DOUBLE_EQ(scoreOf(s, "yellow").precision(), 0.0);
  // Mean over the colors with true pixels: green 1, white 1, yellow 0.
  EXPECT_DOUBLE_EQ(s.meanRecall(), 2.0 / 3);
  // What the false positives truly are: white's 10 are yellow, yellow's 100 background.
  EXPECT_EQ(scoreOf(s, "white").falseFrom, (std::map<std::string, int64_t>{{"yellow", 10}}));
  EXPECT_EQ(scoreOf(s, "yellow").falseFrom, (std::map<std::string, int64_t>{{"background", 100}}));
  EXPECT_TRUE(scoreOf(s, "green").falseFrom.empty());
  // Where the misses went: yellow's 110 true pixels, 100 left unknown and 10 called white;
  // white's 10 that the map would call green lie outside the ROI and do not count.
  EXPECT_EQ(scoreOf(s, "yellow").missedAs, (std::map<std::string, int64_t>{{"unknown", 100}, {"white", 10}}));
  EXPECT_EQ(scoreOf(s, "white").truth, 100);
  EXPECT_TRUE(scoreOf(s, "white").missedAs.empty());
  EXPECT_TRUE(scoreOf(s, "green").missedAs.empty());
  MapScore pooled = s;
  pooled.add(s);
  EXPECT_EQ(scoreOf(pooled, "yellow").missedAs, (std::map<std::string, int64_t>{{"unknown", 200}, {"white", 20}}));
}

TEST(EvalReport, PerColorTableSaysWhatTheMissesWereLabelled) {
  TrialResult t;
  t.world = "w";
  t.segLearnt.pixels = 1100;
  t.segLearnt.correct = 970;
  t.segLearnt.colors = {{"pink", 200, 140, 140, {}, {{"unknown", 50}, {"white", 10}}},
                        {"green", 800, 730, 730, {}, {{"unknown", 70}}},
                        {"blue", 100, 100, 100, {}, {}}};
  const std::string md = evaluationReport({t}, EvalOptions{});
  // Largest first, as shares of the color's true pixels; "none" when nothing was missed.
  EXPECT_NE(md.find("| pink | 200 | 70.0% | 100.0% | unknown 25.0%, white 5.0% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| green | 800 | 91.2% | 100.0% | unknown 8.8% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| blue | 100 | 100.0% | 100.0% | none |"), std::string::npos) << md;
}

TEST(EvalMapScore, CheckNeedsEightyPercentOverFiveHundredPixels) {
  MapScore s;
  s.pixels = 5000;
  s.colors = {{"green", 1000, 1000, 900, {}, {}}, {"white", 500, 500, 400, {}, {}}, {"pink", 499, 499, 499, {}, {}}};
  const auto k = checkColors(s);
  EXPECT_EQ(k[0].verdict, ColorCheck::Verdict::Pass);
  EXPECT_EQ(k[1].verdict, ColorCheck::Verdict::Pass);  // exactly 80% over exactly 500
  EXPECT_EQ(k[2].verdict, ColorCheck::Verdict::Unchecked);
  EXPECT_EQ(checkOutcome(s), CheckOutcome::Unchecked) << "too few pixels never passes silently";
  s.colors[2] = {"pink", 600, 1000, 590, {}, {}};  // recall 98%, precision 59%
  EXPECT_EQ(checkOutcome(s), CheckOutcome::NotVerified);
  s.colors[2] = {"pink", 600, 600, 590, {}, {}};
  EXPECT_EQ(checkOutcome(s), CheckOutcome::Verified);
  EXPECT_EQ(checkOutcome(MapScore{}), CheckOutcome::NotScored);
}

TEST(EvalHLabel, MajorityVoteThenNearestFillOverTwoCells) {
  const World w = defaultWorld();
  const color::Label green = labelOf(w, "green"), white = labelOf(w, "white");
  // Cell (20, 30, 30) of 64^3: 3 green votes, 2 white; away from it only white.
  const cv::Vec3b a(80, 120, 120), b(160, 128, 128);
  std::vector<DriveFrame> training = {frameOf({{a, green}}, 30), frameOf({{a, white}}, 20), frameOf({{b, white}}, 20)};
  color::ColorMap map;
  buildHLabelMap(w, training, map);
  EXPECT_EQ(map.lookup(a[0], a[1], a[2]), green) << "majority";
  EXPECT_EQ(map.lookup(a[0] + 3, a[1], a[2]), green) << "same 64^3 cell";
  EXPECT_EQ(map.lookup(a[0] + 8, a[1], a[2]), green) << "2 cells away: filled";
  EXPECT_EQ(map.lookup(a[0] + 4, a[1] + 4, a[2]), green) << "sqrt(2) cells away: filled";
  EXPECT_EQ(map.lookup(a[0] + 12, a[1], a[2]), 0) << "3 cells away: unknown";
  EXPECT_EQ(map.lookup(a[0] + 8, a[1] + 4, a[2]), 0) << "sqrt(5) cells away: unknown";
  EXPECT_EQ(map.lookup(b[0], b[1], b[2]), white);
}

TEST(EvalHLabel, BoundariesAndColorsOutsideTheScheduleDoNotVote) {
  World w = defaultWorld();
  const color::Label green = labelOf(w, "green");
  // A 5x5 block of green truth on a background ring: only the eroded 3x3 core votes.
  DriveFrame f;
  f.image = cv::Mat(7, 7, CV_8UC3, cv::Scalar(30, 140, 140));
  f.labels = cv::Mat(7, 7, CV_8UC1, cv::Scalar(0));
  f.roi = cv::Mat(7, 7, CV_8UC1, cv::Scalar(255));
  const cv::Rect block(1, 1, 5, 5);
  f.labels(block).setTo(cv::Scalar(green));
  f.image(block).setTo(cv::Scalar(100, 100, 100));
  f.image(cv::Rect(1, 1, 5, 1)).setTo(cv::Scalar(200, 60, 60));  // the block's edge row, another value
  color::ColorMap map;
  buildHLabelMap(w, {f}, map);
  EXPECT_EQ(map.lookup(100, 100, 100), green);
  EXPECT_EQ(map.lookup(200, 60, 60), 0) << "boundary pixels are removed as a careful labeller would";
  // Drop green from the schedule: its pixels vote as unknown.
  w.schedule.colors.erase(std::find(w.schedule.colors.begin(), w.schedule.colors.end(), "green"));
  buildHLabelMap(w, {f}, map);
  EXPECT_EQ(map.lookup(100, 100, 100), 0);
}

TEST(EvalViews, ReferencesNeverTrainOnTheScoredViewsAndEveryLandmarkIsSeen) {
  const World w = defaultWorld();
  const RobotConfig rc;
  const CameraSimulator sim(w, w.illuminations.front());
  const auto scored = landmarkViews(w, sim, rc, 42);
  const auto training = referenceTrainingViews(w, sim, rc, 42);
  ASSERT_FALSE(scored.empty());
  ASSERT_FALSE(training.empty());
  for (const auto& s : scored)
    for (const auto& t : training) {
      EXPECT_NE(s.seed, t.seed);
      EXPECT_GT(std::hypot(s.pose.x - t.pose.x, s.pose.y - t.pose.y) + std::abs(s.pose.theta - t.pose.theta), 0.05)
          << "a training view at a scored view's pose";
    }
  // Every schedule color, landmark colors included, gets pixels to score.
  color::ColorMap empty;
  const MapScore s = scoreMap(w, empty, scored);
  for (const auto& c : s.colors) EXPECT_GT(c.truth, ColorCheck::kMinPixels) << c.color;
}

TEST(EvalHLabel, BuiltFromOtherViewsItScoresTheLandmarkViewsWell) {
  const World w = defaultWorld();
  const RobotConfig rc;
  const CameraSimulator sim(w, w.illuminations.front());
  color::ColorMap map;
  buildHLabelMap(w, referenceTrainingViews(w, sim, rc, 7), map);
  const MapScore s = scoreMap(w, map, landmarkViews(w, sim, rc, 7));
  EXPECT_GT(s.accuracy(), 0.95);
  for (const auto& c : s.colors) EXPECT_GT(c.recall(), 0.8) << c.color;
}

LearnRunResult runWith(const std::string& color, const std::string& failure, double poseError) {
  LearnRunResult r;
  ColorProgress ok;
  ok.name = "green";
  ok.learnt = ok.valid = true;
  ColorProgress bad;
  bad.name = color;
  bad.failure = failure;
  r.colors = {ok, bad};
  for (int i = 0; i <= 100; ++i) {
    TrajectoryPoint p;
    p.t = 0.1 * i;
    p.truth = Pose2{0.01 * i, 0, 0};
    p.estimate = Pose2{p.truth.x + (i >= 50 ? poseError : 0.0), 0, 0};
    p.color = i < 40 ? "green" : color;
    r.trajectory.push_back(p);
  }
  PlanEvent e;
  e.t = 8.0;
  e.event = "gave up on " + color + ": " + failure;
  r.plan.push_back(e);
  r.finalTruth = r.trajectory.back().truth;
  r.finalEstimate = r.trajectory.back().estimate;
  return r;
}

TEST(EvalFailures, EachFailureGetsItsCategory) {
  const std::string rot = "rotation threshold reached without finding the region";
  auto cats = [](const LearnRunResult& r) {
    std::vector<std::string> out;
    for (const auto& f : classifyFailures(r, nullptr)) out.push_back(f.category + ":" + f.color);
    return out;
  };
  EXPECT_EQ(cats(runWith("pink", rot, 0.1)), std::vector<std::string>{"region not found:pink"});
  EXPECT_EQ(cats(runWith("pink", rot, 0.5)), std::vector<std::string>{"lost:pink"}) << "30 cm off when it failed";
  EXPECT_EQ(cats(runWith("pink", "time limit of 60 s reached", 0.0)), std::vector<std::string>{"time limit:pink"});
  EXPECT_EQ(cats(runWith("blue", "Valid() failed: the expected region is not labelled with the learnt color", 0)),
            std::vector<std::string>{"invalid model:blue"});
  LearnRunResult b = runWith("pink", rot, 0.0);
  PlanEvent hit;
  hit.t = 6.0;  // during pink's turn
  hit.event = "blocked";
  b.plan.push_back(hit);
  hit.t = 1.0;  // during green's: not pink's cause
  b.plan.push_back(hit);
  const auto f = classifyFailures(b, nullptr);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1].category, "blocked");
  EXPECT_NE(f[1].detail.find("1 contact"), std::string::npos) << f[1].detail;
}

TEST(EvalFailures, AMapMissingAColorIsSelfCertifiedButNotVerified) {
  const World w = defaultWorld();
  LearnRunResult r;
  r.success = true;  // the run's own Valid() passed every color
  for (const auto& name : w.schedule.colors) {
    ColorProgress c;
    c.name = name;
    c.learnt = c.valid = true;
    r.colors.push_back(c);
  }
  const color::Label green = labelOf(w, "green"), yellow = labelOf(w, "yellow");
  const cv::Vec3b pg(80, 110, 100), py(150, 60, 170);
  r.map.cell(pg[0] >> 1, pg[1] >> 1, pg[2] >> 1) = green;  // yellow is missing from the map
  std::vector<std::pair<cv::Vec3b, color::Label>> kinds = {{pg, green}, {py, yellow}};
  const MapScore s = scoreMap(w, r.map, {frameOf(kinds, 600)});
  EXPECT_EQ(checkOutcome(s), CheckOutcome::NotVerified);
  std::vector<TrialFailure> notVerified, unchecked;
  for (const auto& f : classifyFailures(r, &s)) (f.category == "not verified" ? notVerified : unchecked).push_back(f);
  ASSERT_EQ(notVerified.size(), 1u);
  EXPECT_EQ(notVerified[0].color, "yellow");
  EXPECT_NE(notVerified[0].detail.find("recall 0.0%"), std::string::npos) << notVerified[0].detail;
  EXPECT_NE(notVerified[0].detail.find("600 px"), std::string::npos) << notVerified[0].detail;
  // The schedule's other colors have no scored pixels here: reported as unchecked, never passed.
  EXPECT_EQ(unchecked.size(), w.schedule.colors.size() - 2);
  for (const auto& f : unchecked) EXPECT_EQ(f.category, "unchecked") << f.color;
}

TEST(EvalHonesty, CountsPosesOffTheCarpetAndInsideLandmarks) {
  const World w = defaultWorld();
  HonestyChecker h(w, BodyShape{});
  h.check(w.start);
  const double hx = w.field.length / 2 + w.field.border;
  h.check(Pose2{hx + 0.3, 0, 0});  // beyond the wall
  for (const auto& o : w.objects)
    if (o.kind == ObjectKind::Beacon) {
      h.check(o.pose);  // standing in a beacon
      break;
    }
  EXPECT_EQ(h.count().poses, 3);
  EXPECT_EQ(h.count().offCarpet, 1);
  EXPECT_GE(h.count().bodyOverlaps, 1);
  EXPECT_LE(h.count().bodyOverlaps, 2);
}

TEST(EvalResultsFile, RoundTripsAndRefusesVersionOne) {
  TrialResult t;
  t.world = "w";
  t.worldPath = "w.json";
  t.seed = 9;
  t.selfCertified = true;
  t.check = CheckOutcome::NotVerified;
  t.failures = {{"not verified", "pink", "recall 10.0%, precision 90.0% over 800 px"}};
  t.honesty = {100, 0, 2};
  t.locHLabel.ex = {0.01, 0.02};
  t.segHLabel.pixels = 10;
  t.segHLabel.colors = {{"pink", 3, 4, 2, {{"background", 2}}, {{"unknown", 1}}}};
  EvalOptions opt;
  const nlohmann::json j = trialsToJson({t}, opt);
  EXPECT_EQ(trialsToJson(trialsFromJson(j, "x.json"), opt), j);
  EXPECT_EQ(trialsFromJson(j, "x.json")[0].segHLabel.colors[0].missedAs,
            (std::map<std::string, int64_t>{{"unknown", 1}}));
  nlohmann::json v1 = j;
  v1["version"] = 1;
  try {
    trialsFromJson(v1, "old.json");
    FAIL() << "a version 1 file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("old.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("self_certified"), std::string::npos) << e.what();
  }
  nlohmann::json missing = j;
  missing["results"][0].erase("seg_hlabel");
  EXPECT_THROW(trialsFromJson(missing, "m.json"), InputError);
}

}  // namespace
}  // namespace cp
