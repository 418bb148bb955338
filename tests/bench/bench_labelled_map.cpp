// What learn-regions' color models cost when the 128^3 map is rebuilt: each
// kind fitted to the same pixels of the five soccer colors (drawn from their
// Gaussians), against the paper's fast Gaussian rebuild measured in this run.
// The fast rebuild keeps its <= 1 ms target; the other kinds are reported.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_color_reporter.hpp"
#include "chromaplan/color/labelled_learning.hpp"
#include "chromaplan/color/synthetic.hpp"

using namespace cp::color;

namespace {

const ColorModelSet& soccer() {
  static const ColorModelSet s = soccerModelSet();
  return s;
}

// 20,000 pixels per color from the soccer Gaussians (seeded).
const std::vector<WeightedSamples>& samples() {
  static const std::vector<WeightedSamples> out = [] {
    std::vector<WeightedSamples> v;
    cv::RNG rng(20261217);
    for (size_t k = 1; k <= soccer().size(); ++k) {
      SampleCollector c;
      for (int i = 0; i < 20000; ++i) {
        const cv::Vec3b p = samplePixel(soccer(), static_cast<Label>(k), rng);
        c.add(p[0], p[1], p[2]);
      }
      v.push_back(c.samples());
    }
    return v;
  }();
  return out;
}

void BM_FastGaussian(benchmark::State& st) {
  ColorMap map;
  for (auto _ : st) {
    buildColorMap(soccer(), map);
    benchmark::DoNotOptimize(map.data());
  }
}

void BM_Kind(benchmark::State& st, ModelKind kind) {
  std::vector<DensityModel> models;
  for (const WeightedSamples& s : samples()) models.push_back(DensityModel::fit(kind, s));
  std::vector<DensityMapClass> classes;
  for (size_t k = 0; k < models.size(); ++k)
    classes.push_back(
        {&models[k], std::log(1.0 / static_cast<double>(models.size())), -1e300, static_cast<Label>(k + 1)});
  ColorMap map;
  for (auto _ : st) {
    buildDensityMap(classes, map);
    benchmark::DoNotOptimize(map.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("labelled/fast_gaussian", BM_FastGaussian)
      ->Unit(benchmark::kMicrosecond)
      ->Repetitions(15)
      ->ReportAggregatesOnly(true);
  for (ModelKind k : {ModelKind::kIndependent, ModelKind::kFull, ModelKind::kMixture, ModelKind::kHistogram})
    benchmark::RegisterBenchmark(("labelled/" + modelKindName(k)).c_str(), BM_Kind, k)
        ->Unit(benchmark::kMicrosecond)
        ->Iterations(1)
        ->Repetitions(3)
        ->ReportAggregatesOnly(true);
  cp::bench::MedianReporter rep;
  const int rc = cp::bench::runWithRatios(argc, argv, rep);
  const double fast = rep.median("labelled/fast_gaussian");
  rep.printMsTarget("fast Gaussian rebuild", "labelled/fast_gaussian", 1);
  for (ModelKind k : {ModelKind::kIndependent, ModelKind::kFull, ModelKind::kMixture, ModelKind::kHistogram}) {
    const double t = rep.median("labelled/" + modelKindName(k));
    if (t > 0 && fast > 0)
      std::printf("%-12s map from 5 colors: median %.0f ms = %.0fx the fast Gaussian rebuild (reported, no target)\n",
                  modelKindName(k).c_str(), t / 1000, t / fast);
  }
  return rc;
}
