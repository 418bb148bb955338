#include "chromaplan/eval/evaluation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <mutex>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <thread>

#include "chromaplan/color/segment.hpp"
#include "chromaplan/eval/eval_shard.hpp"
#include "chromaplan/eval/eval_views.hpp"
#include "chromaplan/eval/hlabel_map.hpp"
#include "chromaplan/localization/localization_pipeline.hpp"
#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/plan/path_follower.hpp"
#include "chromaplan/run/unknown_start.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/hash.hpp"
#include "chromaplan/world/illumination_schedule.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp {

namespace {

uint64_t splitmix(uint64_t x) {
  return splitmix64(x);
}

}  // namespace

uint64_t trialSeed(uint64_t base, const std::string& world, int trial) {
  uint64_t h = 1469598103934665603ull;
  for (char c : world) h = (h ^ static_cast<uint8_t>(c)) * 1099511628211ull;
  return splitmix(base ^ splitmix(h ^ splitmix(static_cast<uint64_t>(trial))));
}

std::vector<Pose2> testPoses(const World& world) {
  // Spread over the field, facing different ways; moved to free space if an object is there.
  const double hx = world.field.length / 2, hy = world.field.width / 2;
  const std::vector<Pose2> nominal = {
      {0.45 * hx, 0.35 * hy, 0.0},     {-0.45 * hx, -0.35 * hy, 3.14159}, {0.0, 0.6 * hy, 1.5708},
      {0.7 * hx, -0.55 * hy, -0.7854}, {-0.7 * hx, 0.55 * hy, 2.3562},    {0.0, -0.6 * hy, -1.5708},
  };
  PathPlanner pp(world);
  std::vector<Pose2> out;
  for (const auto& p : nominal) {
    Eigen::Vector2d q = pp.nearestFree(Eigen::Vector2d(p.x, p.y));
    out.push_back(Pose2{q.x(), q.y(), p.theta});
  }
  return out;
}

LearnRunOptions scoringRunOptions(const World& world, const LearnRunOptions& run,
                                  const std::vector<IlluminationChange>& schedule) {
  LearnRunOptions out = run;
  if (!schedule.empty()) out.sim.illumination = schedule.back().preset;
  out.sim.illumination = world.illumination(out.sim.illumination).name;
  out.sim.illuminationSchedule = std::vector<IlluminationChange>{};
  return out;
}

PoseErrorStats driveTestPoses(const World& world, const color::ColorModelSet& models, const color::ColorMap& map,
                              const LearnRunOptions& run, uint64_t seed, std::vector<DriveFrame>* frames, int keepEvery,
                              HonestyChecker* honesty) {
  PoseErrorStats out;
  SimSourceConfig sc = run.sim;
  sc.seed = seed;
  SimSource src(world, sc);
  // The planner's own localization pipeline (odometry batching included), so the
  // drive measures what `learn` runs.
  LocalizationPipeline loc(world, run.planner.localization, sc.robot, seed ^ 0x5eedull);
  loc.filter().reset(world.start, 0.02, 0.02);
  PathPlanner pp(world);
  const RobotConfig& rc = sc.robot;
  std::vector<bool> known(world.colors.size(), false);
  for (size_t i = 0; i < world.colors.size(); ++i) {
    const auto l = static_cast<color::Label>(i + 1);
    known[i] = models.at(l).enabled && models.at(l).stats.count() > 0;
  }
  Frame f;
  int imageCount = 0;
  for (const Pose2& goal : testPoses(world)) {
    std::vector<Eigen::Vector2d> path;
    size_t wp = 0;
    int stillFrames = 0;
    bool planned = false;
    const double t0 = f.timestamp;
    for (int k = 0; k < 40 * 30; ++k) {
      const bool vision = (k % 3 == 0);
      src.setRenderImage(vision);
      src.next(f);
      loc.step(f, map, known);
      if (honesty && f.truePose) honesty->check(*f.truePose);
      if (!f.image.empty()) {
        ++imageCount;
        if (frames && imageCount % keepEvery == 0 && f.truePose) {
          DriveFrame df;
          df.image = f.image.clone();
          df.labels = f.labels.clone();
          df.seed = simFrameSeed(sc.seed, f.index);
          df.pose = *f.truePose;
          df.roi = scoringRoi(
              world,
              Camera(rc.camera, f.cameraPose ? *f.cameraPose : CameraPose::fromRobot(*f.truePose, f.head, rc.head)));
          frames->push_back(df);
        }
      }
      const Pose2 est = loc.estimate();
      if (!planned || k % 90 == 0) {
        path = pp.plan(Eigen::Vector2d(est.x, est.y), Eigen::Vector2d(goal.x, goal.y));
        wp = 0;
        planned = true;
      }
      FollowResult fr = followPath(path, wp, est, goal.theta, rc, 0.05);
      WalkCommand cmd = fr.command;
      // Sweep the head slowly for landmarks, as a localizing robot does.
      cmd.headTarget = HeadAngles{0.7 * std::sin((f.timestamp - t0) * 1.2), -0.2};
      if (fr.atPosition && std::abs(fr.headingError) < 0.06) {
        cmd = WalkCommand{};
        cmd.headTarget = HeadAngles{0.7 * std::sin((f.timestamp - t0) * 1.2), -0.2};
        if (++stillFrames >= 45) break;  // 1.5 s standing to settle the estimate
      } else {
        stillFrames = 0;
      }
      src.command(cmd);
    }
    if (!f.truePose) continue;
    const Pose2 est = loc.estimate();
    out.ex.push_back(std::abs(est.x - f.truePose->x));
    out.ey.push_back(std::abs(est.y - f.truePose->y));
    out.eth.push_back(std::abs(wrapAngle(est.theta - f.truePose->theta)));
  }
  return out;
}

color::ColorModelSet supervisedModels(const World& world, const std::vector<DriveFrame>& frames,
                                      const color::ModelParams& params) {
  color::ColorModelSet set;
  for (const auto& c : world.colors) set.add(c.name, color::Rgb{c.display[0], c.display[1], c.display[2]});
  set.params = params;
  std::vector<bool> learn(world.colors.size(), false);
  for (const auto& n : world.schedule.colors) learn[world.colorIndex(n)] = true;
  const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  for (const auto& f : frames) {
    for (size_t c = 0; c < world.colors.size(); ++c) {
      if (!learn[c]) continue;
      cv::Mat m = f.labels == static_cast<int>(c + 1), core;
      cv::erode(m, core, k3);
      auto& stats = set.at(static_cast<color::Label>(c + 1)).stats;
      for (int y = 0; y < core.rows; ++y) {
        const uint8_t* mr = core.ptr<uint8_t>(y);
        const cv::Vec3b* px = f.image.ptr<cv::Vec3b>(y);
        for (int x = 0; x < core.cols; ++x)
          if (mr[x]) stats.add(px[x][0], px[x][1], px[x][2]);
      }
    }
  }
  return set;
}

namespace {

// A run's self-certified verdict, its ground-truth check and its failures, on `scored`.
struct Verdict {
  bool selfCertified = false, success = false;
  CheckOutcome check = CheckOutcome::NotScored;
  MapScore score;
  std::vector<TrialFailure> failures;
};
Verdict judge(const World& world, const LearnRunResult& res, const std::vector<DriveFrame>* scored) {
  Verdict v;
  v.selfCertified = res.success;
  if (scored) v.score = scoreMap(world, res.map, *scored);
  v.check = checkOutcome(v.score);
  v.success = v.selfCertified && v.check == CheckOutcome::Verified;
  v.failures = classifyFailures(res, scored ? &v.score : nullptr);
  return v;
}

}  // namespace

TrialResult runTrial(const World& world, const std::string& worldPath, int trial, uint64_t seed,
                     const EvalOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  TrialResult tr;
  tr.world = world.name;
  tr.worldPath = worldPath;
  tr.trial = trial;
  tr.seed = seed;
  LearnRunOptions run = opt.run;
  run.sim.seed = seed;
  run.sim.illumination = opt.illumination;
  run.logPath.clear();
  tr.illumination = opt.illumination.empty() ? world.illuminations.front().name : opt.illumination;
  tr.illuminationSchedule = opt.illuminationChanges.value_or(world.illuminationSchedule);
  run.sim.illuminationSchedule = tr.illuminationSchedule;
  tr.watchTime = opt.watchTime.value_or(watchTimeFor(tr.illuminationSchedule));
  run.planner.watchTime = tr.watchTime;
  run.maxRobotTime += tr.watchTime;
  // After a change of light the maps are judged under the new light.
  const LearnRunOptions scoring = scoringRunOptions(world, run, tr.illuminationSchedule);
  tr.finalIllumination = scoring.sim.illumination;
  const RobotConfig& rc = run.sim.robot;
  HonestyChecker honesty(world, rc.body);
  run.onFrame = [&honesty](const Frame& f, const Planner&) {
    if (f.truePose) honesty.check(*f.truePose);
  };

  // Unknown start: the simulator puts the robot at a random legal pose; the planner is not told.
  World runWorld = world;
  if (opt.unknownStart) {
    tr.unknownStart = true;
    runWorld.start = randomLegalStart(world, splitmix(seed ^ 0x57a27ull));
    tr.start = runWorld.start;
    run.planner.unknownStart = true;
  }
  run.planner.recovery = true;
  const LearnRunResult res = runLearning(runWorld, run);
  if (opt.unknownStart) {
    const FixOutcome fo = fixOutcome(res);
    tr.fixTime = fo.fixTime;
    tr.fixWrongMode = fo.wrongMode;
    tr.finalWrongMode = fo.finalWrongMode;
    tr.ambiguous = fo.ambiguous;
    tr.modeSwitches = fo.switches;
  }
  tr.timeToLearn = res.robotTime;
  tr.recoveries = res.recoveries;
  tr.blockedEvents = res.blockedEvents;
  tr.lightChanges = res.lightChanges;
  tr.relearns = res.relearns;
  for (const auto& c : res.colors)
    if (!c.learnt) tr.failedColors.push_back(c.name);

  LearnRunResult resNo;
  if (opt.withoutRecovery) {
    LearnRunOptions r2 = run;
    r2.planner.recovery = false;
    resNo = runLearning(runWorld, r2);
    tr.ranNoRecovery = true;
  }

  std::vector<DriveFrame> scored;
  if (opt.measureLocalization) {
    // The drives share one seed: the same slippage and noise sequence.
    const uint64_t driveSeed = splitmix(seed ^ 0xd41e);
    tr.locLearnt = driveTestPoses(world, res.models, res.map, scoring, driveSeed, &scored, 16, &honesty);
    const CameraSimulator sim(world, world.illumination(tr.finalIllumination), run.sim.simulator);
    for (auto& f : landmarkViews(world, sim, rc, seed)) scored.push_back(std::move(f));
    // The references never see a scored frame: other poses, other noise seeds.
    const std::vector<DriveFrame> training = referenceTrainingViews(world, sim, rc, seed);
    color::ColorMap hlabel, gauss;
    buildHLabelMap(world, training, hlabel);
    // The reference's pixels come from many views: their variance already holds the
    // between-view spread the learner models with its intensity ray.
    color::ModelParams refParams = res.models.params;
    refParams.intensitySpread = 0;
    const color::ColorModelSet sup = supervisedModels(world, training, refParams);
    color::buildColorMap(sup, gauss);
    tr.segHLabel = scoreMap(world, hlabel, scored);
    tr.segSupervised = scoreMap(world, gauss, scored);
    // The HLabel drive localizes with every schedule color known, as the Gaussian one does.
    tr.locHLabel = driveTestPoses(world, sup, hlabel, scoring, driveSeed, nullptr, 16, &honesty);
    tr.locSupervised = driveTestPoses(world, sup, gauss, scoring, driveSeed, nullptr, 16, &honesty);
  }
  const std::vector<DriveFrame>* s = opt.measureLocalization ? &scored : nullptr;
  // Both runs are judged alike, on the same scored frames.
  auto store = [&](const LearnRunResult& r, bool& self, bool& success, CheckOutcome& check, MapScore& score,
                   std::vector<TrialFailure>& failures) {
    Verdict v = judge(world, r, s);
    self = v.selfCertified, success = v.success, check = v.check;
    score = std::move(v.score);
    failures = std::move(v.failures);
  };
  store(res, tr.selfCertified, tr.success, tr.check, tr.segLearnt, tr.failures);
  if (tr.ranNoRecovery)
    store(resNo, tr.selfCertifiedNoRecovery, tr.successNoRecovery, tr.checkNoRecovery, tr.segNoRecovery,
          tr.failuresNoRecovery);
  for (const auto& c : tr.segLearnt.colors)
    for (const auto& p : res.colors)
      if (p.name == c.color && p.learnt && c.predicted >= 200 && c.precision() < 0.3) ++tr.wrongColorsKept;
  tr.honesty = honesty.count();
  tr.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return tr;
}

std::vector<TrialResult> runEvaluation(const std::vector<std::string>& worldPaths, const EvalOptions& opt,
                                       const std::function<void(int, int)>& progress) {
  // Load every world first: a bad file fails before any work starts.
  std::vector<World> worlds;
  worlds.reserve(worldPaths.size());
  for (const auto& p : worldPaths) worlds.push_back(loadWorld(p));
  const std::vector<TrialSlot> jobs =
      shardSlots(static_cast<int>(worlds.size()), opt.trials, ShardSpec{opt.shardIndex, opt.shardCount});
  std::vector<TrialResult> results(jobs.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex progressMutex;
  std::exception_ptr error;
  std::mutex errorMutex;
  auto worker = [&]() {
    for (size_t j = next++; j < jobs.size(); j = next++) {
      try {
        const TrialSlot& jb = jobs[j];
        const World& w = worlds[jb.world];
        results[j] = runTrial(w, worldPaths[jb.world], jb.trial, trialSeed(opt.seed, w.name, jb.trial), opt);
      } catch (...) {
        std::lock_guard<std::mutex> lock(errorMutex);
        if (!error) error = std::current_exception();
      }
      const int d = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progressMutex);
        progress(d, static_cast<int>(jobs.size()));
      }
    }
  };
  const int n = std::max(1, std::min<int>(opt.jobs, static_cast<int>(jobs.size())));
  std::vector<std::thread> threads;
  for (int i = 1; i < n; ++i) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

namespace {

constexpr int kFormatVersion = 2;

nlohmann::json locJson(const PoseErrorStats& s) {
  return {{"ex", s.ex}, {"ey", s.ey}, {"eth", s.eth}};
}
void locFromJson(const nlohmann::json& l, PoseErrorStats& s) {
  s.ex = l.at("ex").get<std::vector<double>>();
  s.ey = l.at("ey").get<std::vector<double>>();
  s.eth = l.at("eth").get<std::vector<double>>();
}

nlohmann::json scoreJson(const MapScore& m) {
  nlohmann::json colors = nlohmann::json::array();
  for (const auto& c : m.colors)
    colors.push_back({{"color", c.color},
                      {"truth", c.truth},
                      {"predicted", c.predicted},
                      {"correct", c.correct},
                      {"false_from", c.falseFrom},
                      {"missed_as", c.missedAs}});
  return {{"pixels", m.pixels}, {"correct", m.correct}, {"colors", colors}};
}
MapScore scoreFromJson(const nlohmann::json& j) {
  MapScore m;
  m.pixels = j.at("pixels").get<int64_t>();
  m.correct = j.at("correct").get<int64_t>();
  for (const auto& c : j.at("colors")) {
    ColorScore& s = m.colors.emplace_back();
    s.color = c.at("color").get<std::string>();
    s.truth = c.at("truth").get<int64_t>();
    s.predicted = c.at("predicted").get<int64_t>();
    s.correct = c.at("correct").get<int64_t>();
    if (c.contains("false_from"))  // absent in files written before it existed
      s.falseFrom = c.at("false_from").get<std::map<std::string, int64_t>>();
    if (c.contains("missed_as"))  // the same
      s.missedAs = c.at("missed_as").get<std::map<std::string, int64_t>>();
  }
  return m;
}

nlohmann::json failuresJson(const std::vector<TrialFailure>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& f : v) a.push_back({{"category", f.category}, {"color", f.color}, {"detail", f.detail}});
  return a;
}
nlohmann::json relearnsJson(const std::vector<RelearnEpisode>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& e : v)
    a.push_back({{"detected_at_s", e.detectedAt},
                 {"trigger", e.trigger},
                 {"relearnt_at_s", e.relearntAt},
                 {"relearnt", e.relearnt},
                 {"failed", e.failed}});
  return a;
}
std::vector<RelearnEpisode> relearnsFromJson(const nlohmann::json& a) {
  std::vector<RelearnEpisode> v;
  for (const auto& e : a) {
    RelearnEpisode r;
    r.detectedAt = e.at("detected_at_s").get<double>();
    r.trigger = e.at("trigger").get<std::string>();
    r.relearntAt = e.at("relearnt_at_s").get<double>();
    r.relearnt = e.at("relearnt").get<std::vector<std::string>>();
    r.failed = e.at("failed").get<std::vector<std::string>>();
    v.push_back(r);
  }
  return v;
}

std::vector<TrialFailure> failuresFromJson(const nlohmann::json& a) {
  std::vector<TrialFailure> v;
  for (const auto& f : a)
    v.push_back(
        {f.at("category").get<std::string>(), f.at("color").get<std::string>(), f.at("detail").get<std::string>()});
  return v;
}

}  // namespace

nlohmann::json trialsToJson(const std::vector<TrialResult>& trials, const EvalOptions& opt) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& t : trials) {
    arr.push_back(
        {{"world", t.world},
         {"world_path", t.worldPath},
         {"trial", t.trial},
         {"seed", t.seed},
         {"illumination", t.illumination},
         {"self_certified", t.selfCertified},
         {"success", t.success},
         {"check", toString(t.check)},
         {"ran_no_recovery", t.ranNoRecovery},
         {"self_certified_no_recovery", t.selfCertifiedNoRecovery},
         {"success_no_recovery", t.successNoRecovery},
         {"check_no_recovery", toString(t.checkNoRecovery)},
         {"time_to_learn_s", t.timeToLearn},
         {"wall_s", t.wallSeconds},
         {"recoveries", t.recoveries},
         {"blocked_events", t.blockedEvents},
         {"failed_colors", t.failedColors},
         {"failures", failuresJson(t.failures)},
         {"failures_no_recovery", failuresJson(t.failuresNoRecovery)},
         {"honesty",
          {{"poses", t.honesty.poses}, {"off_carpet", t.honesty.offCarpet}, {"body_overlaps", t.honesty.bodyOverlaps}}},
         {"loc_learnt", locJson(t.locLearnt)},
         {"loc_hlabel", locJson(t.locHLabel)},
         {"loc_supervised", locJson(t.locSupervised)},
         {"seg_learnt", scoreJson(t.segLearnt)},
         {"seg_hlabel", scoreJson(t.segHLabel)},
         {"seg_supervised", scoreJson(t.segSupervised)},
         {"seg_no_recovery", scoreJson(t.segNoRecovery)},
         {"illumination_schedule", scheduleToJson(t.illuminationSchedule)},
         {"final_illumination", t.finalIllumination},
         {"watch_s", t.watchTime},
         {"light_changes", t.lightChanges},
         {"relearns", relearnsJson(t.relearns)}});
    if (t.unknownStart)
      arr.back()["unknown_start"] = {{"start", {t.start.x, t.start.y, t.start.theta}},
                                     {"fix_s", t.fixTime},
                                     {"fix_wrong_mode", t.fixWrongMode},
                                     {"final_wrong_mode", t.finalWrongMode},
                                     {"ambiguous", t.ambiguous},
                                     {"mode_switches", t.modeSwitches},
                                     {"wrong_colors_kept", t.wrongColorsKept}};
  }
  return {{"format", "chromaplan-eval"},
          {"version", kFormatVersion},
          {"trials_per_world", opt.trials},
          {"base_seed", opt.seed},
          {"shard", {opt.shardIndex, opt.shardCount}},
          {"results", arr}};
}

std::vector<TrialResult> trialsFromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object() || j.value("format", "") != "chromaplan-eval" || !j.contains("results") ||
      !j["results"].is_array())
    throw InputError(source +
                     ": not a chromaplan-eval results file (expected format \"chromaplan-eval\" and results[])");
  // Version 1 files have no ground-truth check: their "success" is what version 2
  // calls "self_certified", and they lack HLabel and per-color scores. Reading
  // them with defaults would pass self-certified runs off as checked ones.
  const int version = j.value("version", 1);
  if (version != kFormatVersion)
    throw InputError(source + ": $.version: " + std::to_string(version) + " (this chromaplan reads version " +
                     std::to_string(kFormatVersion) +
                     "; version 1 lacks results[].self_certified, check, seg_hlabel and the per-color scores: "
                     "re-run eval)");
  std::vector<TrialResult> out;
  size_t i = 0;
  try {
    for (; i < j["results"].size(); ++i) {
      const auto& r = j["results"][i];
      TrialResult t;
      const std::string where = source + ": results[" + std::to_string(i) + "]";
      t.world = r.at("world").get<std::string>();
      t.worldPath = r.at("world_path").get<std::string>();
      t.trial = r.at("trial").get<int>();
      t.seed = r.at("seed").get<uint64_t>();
      t.illumination = r.at("illumination").get<std::string>();
      t.selfCertified = r.at("self_certified").get<bool>();
      t.success = r.at("success").get<bool>();
      t.check = checkOutcomeFromString(r.at("check").get<std::string>(), where + ".check");
      t.ranNoRecovery = r.at("ran_no_recovery").get<bool>();
      t.selfCertifiedNoRecovery = r.at("self_certified_no_recovery").get<bool>();
      t.successNoRecovery = r.at("success_no_recovery").get<bool>();
      t.checkNoRecovery =
          checkOutcomeFromString(r.at("check_no_recovery").get<std::string>(), where + ".check_no_recovery");
      t.timeToLearn = r.at("time_to_learn_s").get<double>();
      t.wallSeconds = r.at("wall_s").get<double>();
      t.recoveries = r.at("recoveries").get<int>();
      t.blockedEvents = r.at("blocked_events").get<int>();
      t.failedColors = r.at("failed_colors").get<std::vector<std::string>>();
      t.failures = failuresFromJson(r.at("failures"));
      t.failuresNoRecovery = failuresFromJson(r.at("failures_no_recovery"));
      const auto& h = r.at("honesty");
      t.honesty = {h.at("poses").get<int64_t>(), h.at("off_carpet").get<int64_t>(),
                   h.at("body_overlaps").get<int64_t>()};
      locFromJson(r.at("loc_learnt"), t.locLearnt);
      locFromJson(r.at("loc_hlabel"), t.locHLabel);
      locFromJson(r.at("loc_supervised"), t.locSupervised);
      t.segLearnt = scoreFromJson(r.at("seg_learnt"));
      t.segHLabel = scoreFromJson(r.at("seg_hlabel"));
      t.segSupervised = scoreFromJson(r.at("seg_supervised"));
      t.segNoRecovery = scoreFromJson(r.at("seg_no_recovery"));
      // Written since issue 10 item 4; files from before it had no change of light.
      if (r.contains("illumination_schedule")) t.illuminationSchedule = scheduleFromJson(r["illumination_schedule"]);
      t.finalIllumination = r.value("final_illumination", t.illumination);
      t.watchTime = r.value("watch_s", 0.0);
      if (r.contains("light_changes")) t.lightChanges = r["light_changes"].get<std::vector<double>>();
      if (r.contains("relearns")) t.relearns = relearnsFromJson(r["relearns"]);
      if (r.contains("unknown_start")) {
        const auto& u = r["unknown_start"];
        t.unknownStart = true;
        const auto st = u.at("start").get<std::vector<double>>();
        if (st.size() != 3) throw InputError(where + ".unknown_start.start: expected [x, y, theta]");
        t.start = Pose2{st[0], st[1], st[2]};
        t.fixTime = u.at("fix_s").get<double>();
        t.fixWrongMode = u.at("fix_wrong_mode").get<bool>();
        t.finalWrongMode = u.at("final_wrong_mode").get<bool>();
        t.ambiguous = u.at("ambiguous").get<bool>();
        t.modeSwitches = u.at("mode_switches").get<int>();
        t.wrongColorsKept = u.at("wrong_colors_kept").get<int>();
      }
      out.push_back(t);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": results[" + std::to_string(i) + "]: " + e.what());
  }
  return out;
}

}  // namespace cp
