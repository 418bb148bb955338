// The particle filter's cost per frame on worlds/default.json: one update with
// the observations recognized in a simulated walk (the figure test_localization
// used to assert as "< 2 ms" in wall time), against the two baselines of the
// same frame measured in the same run: recognizing the observations and
// segmenting the 208x160 frame through a color map.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include "bench_color_reporter.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/localization/localization.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/robot/robot.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

const cp::World& world() {
  static const cp::World w = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  return w;
}

// A 20 s walk with the head scanning: odometry of every step, labels and
// observations of every third frame.
struct Walk {
  std::vector<cp::OdometryDelta> odometry;
  std::vector<cv::Mat> labels;
  std::vector<cp::Camera> cameras;  // robot-relative camera of each observed frame
  std::vector<cp::Observations> observations;
};

const Walk& walk() {
  static const Walk w = [] {
    Walk out;
    const cp::RobotConfig rc;
    cp::RobotModel robot(rc, world().start);
    std::mt19937_64 rng(8);
    const cp::CameraSimulator sim(world(), world().illuminations.front(), cp::SimulatorConfig{});
    const std::vector<bool> known(world().colors.size(), true);
    const double dt = 1.0 / 30;
    for (int k = 0; k < 600; ++k) {
      cp::WalkCommand c;
      c.forward = 0.2;
      c.turn = k < 300 ? 0.3 : -0.2;
      c.headTarget.pan = std::sin(k * dt * 1.5);
      c.headTarget.tilt = -0.25;
      out.odometry.push_back(robot.step(c, dt, rng));
      if (k % 3 != 0) continue;
      const cp::Camera cam(rc.camera, cp::CameraPose::fromRobot(robot.truePose(), robot.head(), rc.head));
      cv::Mat ycc, labels;
      sim.render(cam, cp::CameraMotion{}, k, ycc, &labels);
      const cp::Camera rel(rc.camera, cp::CameraPose::fromRobot(cp::Pose2{}, robot.head(), rc.head));
      out.observations.push_back(cp::recognizeObjects(world(), known, labels, rel));
      out.labels.push_back(labels);
      out.cameras.push_back(rel);
    }
    return out;
  }();
  return w;
}

void BM_FilterUpdate(benchmark::State& state) {
  const Walk& w = walk();
  cp::ParticleFilter pf(world(), cp::ParticleFilterOptions{}, 7);
  pf.reset(world().start, 0.02, 0.02);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % w.observations.size();
    pf.predict(w.odometry[3 * k]);
    benchmark::DoNotOptimize(pf.update(w.observations[k]));
  }
}

void BM_Recognize(benchmark::State& state) {
  const Walk& w = walk();
  const std::vector<bool> known(world().colors.size(), true);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % w.labels.size();
    benchmark::DoNotOptimize(cp::recognizeObjects(world(), known, w.labels[k], w.cameras[k]));
  }
}

void BM_SegmentFrame(benchmark::State& state) {
  const Walk& w = walk();
  cp::color::ColorMap map;
  cv::Mat ycc(w.labels.front().size(), CV_8UC3, cv::Scalar(90, 120, 140)), out;
  for (auto _ : state) {
    cp::color::segment(map, ycc, out);
    benchmark::DoNotOptimize(out.data);
  }
}

constexpr int kReps = 5;

}  // namespace

BENCHMARK(BM_FilterUpdate)->Unit(benchmark::kMicrosecond)->Repetitions(kReps)->ReportAggregatesOnly(true);
BENCHMARK(BM_Recognize)->Unit(benchmark::kMicrosecond)->Repetitions(kReps)->ReportAggregatesOnly(true);
BENCHMARK(BM_SegmentFrame)->Unit(benchmark::kMicrosecond)->Repetitions(kReps)->ReportAggregatesOnly(true);

int main(int argc, char** argv) {
  try {
    (void)walk();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_localization: %s\n", e.what());
    return 1;
  }
  cp::bench::MedianReporter rep;
  if (cp::bench::runWithRatios(argc, argv, rep) != 0) return 1;
  benchmark::Shutdown();
  const double update = rep.median("BM_FilterUpdate");
  if (update > 0)
    std::printf("filter update (predict + update) %.1f us per observed frame (target < 2000 us) %s\n", update,
                update < 2000 ? "OK" : "MISSED");
  const double recognize = rep.median("BM_Recognize"), segment = rep.median("BM_SegmentFrame");
  if (update > 0 && recognize > 0 && segment > 0) {
    std::printf("ratio filter-update/recognize = %.2fx\n", update / recognize);
    std::printf("ratio filter-update/segment-frame = %.2fx\n", update / segment);
  }
  return 0;
}
