// Camera simulator throughput at 208x160 with 2x2 supersampling on a realistic
// soccer world, vs the 1000 frames/s target and vs the naive ray-cast reference.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "chromaplan/robot/camera.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/sim/sim_worlds.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

struct Setup {
  cp::World world = cp::sim::makeSoccerWorld();
  cp::CameraSimulator sim{world, world.illuminations.front()};
  std::vector<cp::Camera> cams;
  Setup() {
    // A sweep of robot poses and head angles over the field.
    for (int i = 0; i < 64; ++i) {
      cp::Pose2 p{-1.5 + 3.0 * (i % 8) / 7.0, -1.0 + 2.0 * (i / 8) / 7.0, i * 0.7};
      cp::HeadAngles h{0.4 * std::sin(i * 1.3), -0.3 + 0.35 * std::cos(i * 0.9)};
      cams.emplace_back(cp::CameraIntrinsics{}, cp::CameraPose::fromRobot(p, h, cp::HeadGeometry{}));
    }
  }
};
Setup& setup() {
  static Setup s;
  return s;
}

double g_fastFps = 0, g_refFps = 0, g_defaultFps = 0;

// Mixed motion: a third of the frames still, a third walking (gait jitter), a third
// walking while turning the body and head (motion blur of 1-4 px).
void BM_SimRender(benchmark::State& state) {
  Setup& s = setup();
  cv::Mat img, lab;
  size_t i = 0;
  for (auto _ : state) {
    cp::CameraMotion mo;
    mo.walking = i % 3 != 0;
    mo.gaitPhase = static_cast<double>(i % 15) / 15.0;
    if (i % 3 == 2) {
      mo.turn = 0.6;
      mo.headPanRate = 0.3 * static_cast<double>(i % 5);
    }
    s.sim.render(s.cams[i % s.cams.size()], mo, i, img, &lab);
    benchmark::DoNotOptimize(img.data);
    benchmark::DoNotOptimize(lab.data);
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

void BM_SimRenderReference(benchmark::State& state) {
  Setup& s = setup();
  cv::Mat img, lab;
  cp::CameraMotion mo;
  size_t i = 0;
  for (auto _ : state) {
    // Same poses and motion mix as BM_SimRender.
    mo = cp::CameraMotion{};
    mo.walking = i % 3 != 0;
    mo.gaitPhase = static_cast<double>(i % 15) / 15.0;
    if (i % 3 == 2) {
      mo.turn = 0.6;
      mo.headPanRate = 0.3 * static_cast<double>(i % 5);
    }
    s.sim.renderReference(s.cams[i % s.cams.size()], mo, i, img, &lab);
    benchmark::DoNotOptimize(img.data);
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

// The shipped worlds/default.json (48 regions incl. 23 line segments), same poses.
void BM_SimRenderDefaultWorld(benchmark::State& state) {
  cp::World w;
  try {
    w = cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const cp::CameraSimulator sim(w, w.illuminations.front());
  Setup& s = setup();
  cv::Mat img, lab;
  size_t i = 0;
  for (auto _ : state) {
    cp::CameraMotion mo;
    mo.walking = i % 3 != 0;
    mo.gaitPhase = static_cast<double>(i % 15) / 15.0;
    if (i % 3 == 2) mo.turn = 0.6;
    sim.render(s.cams[i % s.cams.size()], mo, i, img, &lab);
    benchmark::DoNotOptimize(img.data);
    ++i;
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

}  // namespace

BENCHMARK(BM_SimRenderDefaultWorld)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK(BM_SimRender)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_SimRenderReference)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// Custom reporter hook: print frames/s and the ratios after the run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration) continue;
      const double secPerIter = r.cpu_accumulated_time / static_cast<double>(r.iterations);
      const double fps = 1.0 / secPerIter;
      if (r.benchmark_name().find("Reference") != std::string::npos)
        g_refFps = fps;
      else if (r.benchmark_name().find("DefaultWorld") != std::string::npos)
        g_defaultFps = fps;
      else
        g_fastFps = fps;
    }
  }
};

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  benchmark::Shutdown();
  size_t nregions = 0;
  for (const auto& o : setup().world.objects) nregions += o.regions.size();
  std::printf("\nframes/s from CPU time per frame, one thread\n");
  std::printf("world: %zu regions (+26 room polygons), 208x160, supersample %d\n", nregions,
              setup().sim.config().supersample);
  if (g_fastFps > 0)
    std::printf("fast renderer:      %9.1f frames/s  (%.2f x the 1000 fps target) %s\n", g_fastFps, g_fastFps / 1000.0,
                g_fastFps >= 1000 ? "PASS" : "BELOW TARGET");
  if (g_defaultFps > 0)
    std::printf("worlds/default.json: %9.1f frames/s  (%.2f x the target)\n", g_defaultFps, g_defaultFps / 1000.0);
  if (g_refFps > 0) std::printf("reference ray-cast: %9.1f frames/s\n", g_refFps);
  if (g_fastFps > 0 && g_refFps > 0) std::printf("speed-up vs reference: %.1f x\n", g_fastFps / g_refFps);
  return 0;
}
