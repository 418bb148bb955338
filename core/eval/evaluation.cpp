#include "chromaplan/eval/evaluation.hpp"

#include <algorithm>
#include <atomic>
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
#include "chromaplan/localization/localization_pipeline.hpp"
#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/plan/path_follower.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/hash.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp {

namespace {

uint64_t splitmix(uint64_t x) {
  return splitmix64(x);
}

struct MeanSd {
  double mean = 0, sd = 0;
  int n = 0;
};
MeanSd meanSd(const std::vector<double>& v) {
  MeanSd m;
  m.n = static_cast<int>(v.size());
  if (v.empty()) return m;
  m.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  double s = 0;
  for (double x : v) s += (x - m.mean) * (x - m.mean);
  m.sd = v.size() > 1 ? std::sqrt(s / (v.size() - 1)) : 0;
  return m;
}

std::string fmt(double v, int prec) {
  std::ostringstream ss;
  ss << std::fixed << std::setprecision(prec) << v;
  return ss.str();
}
std::string pm(const MeanSd& m, double scale, int prec, const char* unit) {
  if (m.n == 0) return "n/a";
  return fmt(m.mean * scale, prec) + " ± " + fmt(m.sd * scale, prec) + unit;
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

PoseErrorStats driveTestPoses(const World& world, const color::ColorModelSet& models, const color::ColorMap& map,
                              const LearnRunOptions& run, uint64_t seed, std::vector<DriveFrame>* frames,
                              int keepEvery) {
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
      if (!f.image.empty()) {
        ++imageCount;
        if (frames && imageCount % keepEvery == 0 && f.truePose) {
          DriveFrame df;
          df.image = f.image.clone();
          df.labels = f.labels.clone();
          Camera trueCam(rc.camera, f.cameraPose ? *f.cameraPose : CameraPose::fromRobot(*f.truePose, f.head, rc.head));
          // "On or around the field": pixels the world model covers (carpet, lines,
          // walls, goals, beacons) grown by 2 px for their borders, and below the horizon.
          cv::Mat onField = projectModel(world, trueCam).regionIds != 0;
          cv::dilate(onField, onField, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
          df.roi = belowHorizonMask(trueCam) & onField;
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

double segmentationAccuracy(const color::ColorMap& map, const std::vector<DriveFrame>& frames) {
  int64_t total = 0, correct = 0;
  cv::Mat pred;
  for (const auto& f : frames) {
    color::segment(map, f.image, pred);
    for (int y = 0; y < pred.rows; ++y) {
      const uint8_t* p = pred.ptr<uint8_t>(y);
      const uint8_t* g = f.labels.ptr<uint8_t>(y);
      const uint8_t* r = f.roi.ptr<uint8_t>(y);
      for (int x = 0; x < pred.cols; ++x)
        if (r[x]) {
          ++total;
          correct += p[x] == g[x];
        }
    }
  }
  return total ? static_cast<double>(correct) / total : 0.0;
}

TrialResult runTrial(const World& world, const std::string& worldPath, int trial, uint64_t seed,
                     const EvalOptions& opt) {
  TrialResult tr;
  tr.world = world.name;
  tr.worldPath = worldPath;
  tr.trial = trial;
  tr.seed = seed;
  LearnRunOptions run = opt.run;
  run.sim.seed = seed;
  run.sim.illumination = opt.illumination;
  run.logPath.clear();
  run.onFrame = nullptr;
  tr.illumination = opt.illumination.empty() ? world.illuminations.front().name : opt.illumination;

  run.planner.recovery = true;
  LearnRunResult res = runLearning(world, run);
  tr.success = res.success;
  tr.timeToLearn = res.robotTime;
  tr.wallSeconds = res.wallSeconds;
  tr.recoveries = res.recoveries;
  for (const auto& c : res.colors)
    if (!c.learnt) tr.failedColors.push_back(c.name);

  if (opt.withoutRecovery) {
    LearnRunOptions r2 = run;
    r2.planner.recovery = false;
    LearnRunResult res2 = runLearning(world, r2);
    tr.successNoRecovery = res2.success;
    tr.ranNoRecovery = true;
  }

  if (opt.measureLocalization) {
    // Both drives use the same seed: the same slippage and noise sequence.
    const uint64_t driveSeed = splitmix(seed ^ 0xd41e);
    std::vector<DriveFrame> frames;
    tr.locLearnt = driveTestPoses(world, res.models, res.map, run, driveSeed, &frames);
    // Supervised map from the even frames; both maps are scored on the odd ones.
    std::vector<DriveFrame> fit, test;
    for (size_t i = 0; i < frames.size(); ++i) (i % 2 ? test : fit).push_back(frames[i]);
    color::ColorModelSet sup = supervisedModels(world, fit, res.models.params);
    color::ColorMap supMap;
    color::buildColorMap(sup, supMap);
    tr.segLearnt = segmentationAccuracy(res.map, test);
    tr.segSupervised = segmentationAccuracy(supMap, test);
    tr.locSupervised = driveTestPoses(world, sup, supMap, run, driveSeed);
  }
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

nlohmann::json trialsToJson(const std::vector<TrialResult>& trials, const EvalOptions& opt) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& t : trials) {
    arr.push_back(
        {{"world", t.world},
         {"world_path", t.worldPath},
         {"trial", t.trial},
         {"seed", t.seed},
         {"illumination", t.illumination},
         {"success", t.success},
         {"success_no_recovery", t.successNoRecovery},
         {"ran_no_recovery", t.ranNoRecovery},
         {"time_to_learn_s", t.timeToLearn},
         {"wall_s", t.wallSeconds},
         {"recoveries", t.recoveries},
         {"failed_colors", t.failedColors},
         {"loc_learnt", {{"ex", t.locLearnt.ex}, {"ey", t.locLearnt.ey}, {"eth", t.locLearnt.eth}}},
         {"loc_supervised", {{"ex", t.locSupervised.ex}, {"ey", t.locSupervised.ey}, {"eth", t.locSupervised.eth}}},
         {"seg_learnt", t.segLearnt},
         {"seg_supervised", t.segSupervised}});
  }
  return {{"format", "chromaplan-eval"},
          {"version", 1},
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
  std::vector<TrialResult> out;
  size_t i = 0;
  try {
    for (; i < j["results"].size(); ++i) {
      const auto& r = j["results"][i];
      TrialResult t;
      t.world = r.at("world").get<std::string>();
      t.worldPath = r.value("world_path", "");
      t.trial = r.at("trial").get<int>();
      t.seed = r.at("seed").get<uint64_t>();
      t.illumination = r.value("illumination", "");
      t.success = r.at("success").get<bool>();
      t.successNoRecovery = r.value("success_no_recovery", false);
      t.ranNoRecovery = r.value("ran_no_recovery", false);
      t.timeToLearn = r.at("time_to_learn_s").get<double>();
      t.wallSeconds = r.value("wall_s", 0.0);
      t.recoveries = r.value("recoveries", 0);
      t.failedColors = r.value("failed_colors", std::vector<std::string>{});
      auto loc = [](const nlohmann::json& l, PoseErrorStats& s) {
        s.ex = l.at("ex").get<std::vector<double>>();
        s.ey = l.at("ey").get<std::vector<double>>();
        s.eth = l.at("eth").get<std::vector<double>>();
      };
      loc(r.at("loc_learnt"), t.locLearnt);
      loc(r.at("loc_supervised"), t.locSupervised);
      t.segLearnt = r.at("seg_learnt").get<double>();
      t.segSupervised = r.at("seg_supervised").get<double>();
      out.push_back(t);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": results[" + std::to_string(i) + "]: " + e.what());
  }
  return out;
}

std::string evaluationReport(const std::vector<TrialResult>& trials) {
  std::map<std::string, std::vector<const TrialResult*>> byWorld;
  std::vector<std::string> order;
  for (const auto& t : trials) {
    const std::string key = t.world + (t.illumination.empty() ? "" : " / " + t.illumination);
    if (!byWorld.count(key)) order.push_back(key);
    byWorld[key].push_back(&t);
  }
  std::ostringstream md;
  md << "# chromaplan evaluation\n\n";
  md << "Trials: " << trials.size()
     << ". A trial succeeds if every color is learnt and valid. Localization error is "
        "the absolute error at 6 test poses reached using only the map; segmentation accuracy counts pixels on or "
        "around the field (the world model's projection grown by 2 px) below the horizon, against ground truth. The "
        "supervised map is fitted to ground-truth "
        "labels of the same drive (the paper's hand-labelled baseline).\n\n";
  md << "| configuration | trials | success | success w/o recovery | loc X learnt | loc Y learnt | loc θ learnt | loc "
        "X "
        "supervised | loc Y supervised | loc θ supervised | seg learnt | seg supervised | time to learn |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<double> rates, ratesNo;
  PoseErrorStats allL, allS;
  std::vector<double> segL, segS, ttl;
  for (const auto& key : order) {
    const auto& v = byWorld[key];
    int ok = 0, okNo = 0, ranNo = 0;
    PoseErrorStats l, s;
    std::vector<double> sl, ss, tt;
    for (const auto* t : v) {
      ok += t->success;
      okNo += t->successNoRecovery;
      ranNo += t->ranNoRecovery;
      auto app = [](std::vector<double>& a, const std::vector<double>& b) { a.insert(a.end(), b.begin(), b.end()); };
      app(l.ex, t->locLearnt.ex), app(l.ey, t->locLearnt.ey), app(l.eth, t->locLearnt.eth);
      app(s.ex, t->locSupervised.ex), app(s.ey, t->locSupervised.ey), app(s.eth, t->locSupervised.eth);
      if (t->segLearnt >= 0) sl.push_back(t->segLearnt), ss.push_back(t->segSupervised);
      if (t->success) tt.push_back(t->timeToLearn);
    }
    const double rate = static_cast<double>(ok) / v.size();
    rates.push_back(rate);
    if (ranNo) ratesNo.push_back(static_cast<double>(okNo) / ranNo);
    md << "| " << key << " | " << v.size() << " | " << fmt(100 * rate, 0) << "% | "
       << (ranNo ? fmt(100.0 * okNo / ranNo, 0) + "%" : "n/a") << " | " << pm(meanSd(l.ex), 100, 1, " cm") << " | "
       << pm(meanSd(l.ey), 100, 1, " cm") << " | " << pm(meanSd(l.eth), 180 / M_PI, 1, "°") << " | "
       << pm(meanSd(s.ex), 100, 1, " cm") << " | " << pm(meanSd(s.ey), 100, 1, " cm") << " | "
       << pm(meanSd(s.eth), 180 / M_PI, 1, "°") << " | " << (sl.empty() ? "n/a" : fmt(100 * meanSd(sl).mean, 1) + "%")
       << " | " << (ss.empty() ? "n/a" : fmt(100 * meanSd(ss).mean, 1) + "%") << " | " << pm(meanSd(tt), 1, 1, " s")
       << " |\n";
    allL.ex.insert(allL.ex.end(), l.ex.begin(), l.ex.end());
    allL.ey.insert(allL.ey.end(), l.ey.begin(), l.ey.end());
    allL.eth.insert(allL.eth.end(), l.eth.begin(), l.eth.end());
    allS.ex.insert(allS.ex.end(), s.ex.begin(), s.ex.end());
    allS.ey.insert(allS.ey.end(), s.ey.begin(), s.ey.end());
    allS.eth.insert(allS.eth.end(), s.eth.begin(), s.eth.end());
    segL.insert(segL.end(), sl.begin(), sl.end());
    segS.insert(segS.end(), ss.begin(), ss.end());
    ttl.insert(ttl.end(), tt.begin(), tt.end());
  }
  const MeanSd r = meanSd(rates), rn = meanSd(ratesNo);
  const double worst = rates.empty() ? 0 : *std::min_element(rates.begin(), rates.end());
  const double best = rates.empty() ? 0 : *std::max_element(rates.begin(), rates.end());
  const double worstNo = ratesNo.empty() ? 0 : *std::min_element(ratesNo.begin(), ratesNo.end());
  md << "\n## Overall, beside the paper (Sridharan & Stone, Table 1)\n\n";
  md << "| measure | paper, greedy | paper, hand-labelled | ICINCO 2008 | chromaplan (recovery) | chromaplan (no "
        "recovery) | chromaplan supervised map |\n";
  md << "|---|---|---|---|---|---|---|\n";
  md << "| planning success, average | 90.0 ± 10.7% | | 100% | " << fmt(100 * r.mean, 1) << " ± " << fmt(100 * r.sd, 1)
     << "% | " << (ratesNo.empty() ? "n/a" : fmt(100 * rn.mean, 1) + " ± " + fmt(100 * rn.sd, 1) + "%") << " | |\n";
  md << "| planning success, worst | 70% | | | " << fmt(100 * worst, 0) << "% | "
     << (ratesNo.empty() ? "n/a" : fmt(100 * worstNo, 0) + "%") << " | |\n";
  md << "| planning success, best | 100% | | | " << fmt(100 * best, 0) << "% | | |\n";
  md << "| localization error X | 8.6 ± 3.7 cm | ≈6 cm | 7.6 cm | " << pm(meanSd(allL.ex), 100, 1, " cm") << " | | "
     << pm(meanSd(allS.ex), 100, 1, " cm") << " |\n";
  md << "| localization error Y | 13.1 ± 5.3 cm | ≈8 cm | 11.1 cm | " << pm(meanSd(allL.ey), 100, 1, " cm") << " | | "
     << pm(meanSd(allS.ey), 100, 1, " cm") << " |\n";
  md << "| localization error θ | 9.0 ± 7.7° | ≈4° | 9° | " << pm(meanSd(allL.eth), 180 / M_PI, 1, "°") << " | | "
     << pm(meanSd(allS.eth), 180 / M_PI, 1, "°") << " |\n";
  md << "| segmentation accuracy | 96.7% | 99% | | " << (segL.empty() ? "n/a" : fmt(100 * meanSd(segL).mean, 1) + "%")
     << " | | " << (segS.empty() ? "n/a" : fmt(100 * meanSd(segS).mean, 1) + "%") << " |\n";
  md << "| time to learn (robot) | < 5 min | > 1 h labelling | ≈6 min | " << pm(meanSd(ttl), 1, 1, " s") << " | | |\n";
  return md.str();
}

}  // namespace cp
