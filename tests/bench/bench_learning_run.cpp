// A full planned-learning run on worlds/default.json (simulator in closed loop,
// no log) against real time, plus the cost of one planner step with and without
// an image and of one simulator render measured in the same run, so the planner's
// share of a frame is visible.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "bench_color_reporter.hpp"
#include "chromaplan/run/learning_run.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/stream/sim_source.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

const cp::World& world() {
  static const cp::World w = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  return w;
}

double g_robotSeconds = 0;  // robot time of one run (deterministic for the seed)
bool g_runSucceeded = false;

void BM_LearningRun(benchmark::State& state) {
  cp::LearnRunOptions opt;
  opt.sim.seed = 1;
  double robot = 0;
  int64_t frames = 0;
  for (auto _ : state) {
    const cp::LearnRunResult r = cp::runLearning(world(), opt);
    robot = r.robotTime;
    frames += r.frames;
    g_runSucceeded = r.success;
    benchmark::DoNotOptimize(r.map.data());
  }
  g_robotSeconds = robot;
  state.counters["robot_s"] = robot;
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

// Frames of a closed-loop run in which every frame carries an image, so that a fresh
// planner fed these frames walks through the same phases as the recorded one.
struct Recording {
  std::vector<cp::Frame> withImage, withoutImage;
  std::vector<cp::Camera> cameras;  // true camera of each frame, for the render benchmark
  std::vector<cp::CameraMotion> motions;
  cp::PlannerOptions planner;
};

const Recording& recording() {
  static const Recording rec = [] {
    Recording r;
    cp::SimSourceConfig sc;
    sc.seed = 1;
    r.planner.robot = sc.robot;
    cp::Planner p(world(), r.planner, sc.seed);
    cp::SimSource src(world(), sc);
    cp::Frame f;
    while (r.withImage.size() < 900 && src.next(f)) {
      const cp::WalkCommand cmd = p.step(f);
      src.command(cmd);
      r.withImage.push_back(f);
      cp::Frame n = f;
      n.image = cv::Mat();
      n.labels = cv::Mat();
      r.withoutImage.push_back(n);
      const cp::Pose2 truth = f.truePose ? *f.truePose : f.odometryPose;
      r.cameras.emplace_back(sc.robot.camera, cp::CameraPose::fromRobot(truth, f.head, sc.robot.head));
      cp::CameraMotion mo;
      mo.walking = src.robot().walking();
      mo.gaitPhase = src.robot().gaitPhase();
      mo.forward = src.robot().lastVelocity().forward;
      mo.turn = src.robot().lastVelocity().turn;
      r.motions.push_back(mo);
      if (p.done()) break;
    }
    return r;
  }();
  return rec;
}

void stepFrames(benchmark::State& state, const std::vector<cp::Frame>& frames) {
  const Recording& rec = recording();
  auto planner = std::make_unique<cp::Planner>(world(), rec.planner, 1);
  size_t i = 0;
  for (auto _ : state) {
    if (i == frames.size() || planner->done()) {
      state.PauseTiming();
      planner = std::make_unique<cp::Planner>(world(), rec.planner, 1);
      i = 0;
      state.ResumeTiming();
    }
    const cp::WalkCommand c = planner->step(frames[i++]);
    benchmark::DoNotOptimize(c);
  }
  state.counters["frames"] = static_cast<double>(frames.size());
}

void BM_PlannerStepWithImage(benchmark::State& state) {
  stepFrames(state, recording().withImage);
}
void BM_PlannerStepWithoutImage(benchmark::State& state) {
  stepFrames(state, recording().withoutImage);
}

// The simulator render of the same frames (image + labels, as SimSource does).
void BM_SimRender(benchmark::State& state) {
  const Recording& rec = recording();
  const cp::CameraSimulator sim(world(), world().illuminations.front());
  cv::Mat img, lab;
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % rec.cameras.size();
    sim.render(rec.cameras[k], rec.motions[k], k, img, &lab);
    benchmark::DoNotOptimize(img.data);
  }
}

constexpr int kReps = 5;

// Also keeps the median real (wall) time of each benchmark.
class Reporter : public cp::bench::MedianReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    MedianReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
        wall_[r.run_name.function_name] = r.GetAdjustedRealTime();
  }
  double wall(const std::string& name) const {
    auto it = wall_.find(name);
    return it == wall_.end() ? -1.0 : it->second;
  }

 private:
  std::map<std::string, double> wall_;
};

}  // namespace

BENCHMARK(BM_LearningRun)->Unit(benchmark::kMicrosecond)->Repetitions(kReps)->ReportAggregatesOnly(true);
BENCHMARK(BM_PlannerStepWithImage)->Unit(benchmark::kMicrosecond)->Repetitions(kReps)->ReportAggregatesOnly(true);
BENCHMARK(BM_PlannerStepWithoutImage)->Unit(benchmark::kMicrosecond)->Repetitions(kReps)->ReportAggregatesOnly(true);
BENCHMARK(BM_SimRender)->Unit(benchmark::kMicrosecond)->Repetitions(kReps)->ReportAggregatesOnly(true);

int main(int argc, char** argv) {
  try {
    (void)world();
    (void)recording();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_learning_run: %s\n", e.what());
    return 1;
  }
  Reporter rep;
  if (cp::bench::runWithRatios(argc, argv, rep) != 0) return 1;
  benchmark::Shutdown();

  const double wallUs = rep.wall("BM_LearningRun"), cpuUs = rep.median("BM_LearningRun");
  if (wallUs > 0 && g_robotSeconds > 0) {
    const double ratio = g_robotSeconds / (wallUs * 1e-6);
    std::printf("learning run: %.1f s of robot time (%s), median wall %.3f s, cpu %.3f s over %d repetitions\n",
                g_robotSeconds, g_runSucceeded ? "every color learnt" : "NOT every color learnt", wallUs * 1e-6,
                cpuUs * 1e-6, kReps);
    std::printf("ratio real-time/wall = %.0fx (target >= 200x) %s\n", ratio, ratio >= 200 ? "OK" : "MISSED");
    std::printf("ratio real-time/cpu  = %.0fx\n", g_robotSeconds / (cpuUs * 1e-6));
  }
  const double withImg = rep.median("BM_PlannerStepWithImage"), noImg = rep.median("BM_PlannerStepWithoutImage"),
               render = rep.median("BM_SimRender");
  if (withImg > 0 && noImg > 0 && render > 0) {
    std::printf("planner step with image %.1f us, without %.1f us; simulator render %.1f us\n", withImg, noImg, render);
    std::printf("ratio planner-step-with-image/render = %.2fx\n", withImg / render);
    std::printf("ratio planner-step-without-image/render = %.3fx\n", noImg / render);
    std::printf("ratio step-with-image/step-without-image = %.1fx\n", withImg / noImg);
  }
  return 0;
}
