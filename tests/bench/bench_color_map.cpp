// Color-map rebuild: fast separable build vs the straightforward per-cell loop
// with exp() vs cv::ml::NormalBayesClassifier::predict over every cell centre.
// Prints the ratios measured in this run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/ml.hpp>

#include "bench_color_reporter.hpp"
#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/synthetic.hpp"

using namespace cp::color;

namespace {

// The naive baseline: every color's Eq. 2 evaluated with exp() at every cell.
// Only per-color constants are hoisted.
void naiveExpBuild(const ColorModelSet& set, ColorMap& map) {
  struct G {
    double mean[3], var[3], norm;
  };
  std::vector<G> gs;
  std::vector<Label> labels;
  for (size_t k = 1; k <= set.size(); ++k) {
    G g;
    double sp = 1;
    for (int c = 0; c < 3; ++c) {
      g.mean[c] = set.at(static_cast<Label>(k)).stats.mean(c);
      g.var[c] = set.variance(static_cast<Label>(k), c);
      sp *= std::sqrt(g.var[c]);
    }
    g.norm = 1.0 / (std::pow(2 * M_PI, 1.5) * sp);
    gs.push_back(g);
    labels.push_back(static_cast<Label>(k));
  }
  const double b2 = unknownBound2(set.params);
  for (int iy = 0; iy < 128; ++iy)
    for (int icb = 0; icb < 128; ++icb)
      for (int icr = 0; icr < 128; ++icr) {
        const double x[3] = {2.0 * iy + 0.5, 2.0 * icb + 0.5, 2.0 * icr + 0.5};
        double best = -1;
        Label bl = 0;
        for (size_t k = 0; k < gs.size(); ++k) {
          double d2 = 0;
          for (int c = 0; c < 3; ++c) d2 += (x[c] - gs[k].mean[c]) * (x[c] - gs[k].mean[c]) / gs[k].var[c];
          const double p = gs[k].norm * std::exp(-0.5 * d2);
          if (d2 <= b2 && p > best) {
            best = p;
            bl = labels[k];
          }
        }
        map.cell(iy, icb, icr) = bl;
      }
}

const ColorModelSet& soccer() {
  static const ColorModelSet s = soccerModelSet();
  return s;
}

void BM_Fast(benchmark::State& st) {
  ColorMap map;
  for (auto _ : st) {
    buildColorMap(soccer(), map);
    benchmark::DoNotOptimize(map.data());
  }
}

void BM_FastNoBound(benchmark::State& st) {
  ColorModelSet s = soccer();
  s.params.unknownBound = 0;  // worst case: every cell evaluates every color
  ColorMap map;
  for (auto _ : st) {
    buildColorMap(s, map);
    benchmark::DoNotOptimize(map.data());
  }
}

void BM_NaiveExp(benchmark::State& st) {
  ColorMap map;
  for (auto _ : st) {
    naiveExpBuild(soccer(), map);
    benchmark::DoNotOptimize(map.data());
  }
}

void BM_NormalBayes(benchmark::State& st) {
  // Trained on samples drawn from the same Gaussians.
  const ColorModelSet& s = soccer();
  cv::RNG rng(42);
  const int perColor = 2000;
  cv::Mat samples(static_cast<int>(s.size()) * perColor, 3, CV_32F), responses(samples.rows, 1, CV_32S);
  for (int k = 0; k < static_cast<int>(s.size()); ++k)
    for (int i = 0; i < perColor; ++i) {
      const int r = k * perColor + i;
      for (int c = 0; c < 3; ++c)
        samples.at<float>(r, c) = static_cast<float>(s.at(static_cast<Label>(k + 1)).stats.mean(c) +
                                                     rng.gaussian(std::sqrt(s.variance(static_cast<Label>(k + 1), c))));
      responses.at<int>(r) = k + 1;
    }
  auto nbc = cv::ml::NormalBayesClassifier::create();
  nbc->train(samples, cv::ml::ROW_SAMPLE, responses);
  cv::Mat centres(static_cast<int>(ColorMap::kCells), 3, CV_32F);
  for (int i = 0; i < static_cast<int>(ColorMap::kCells); ++i) {
    centres.at<float>(i, 0) = 2.0f * (i >> 14) + 0.5f;
    centres.at<float>(i, 1) = 2.0f * ((i >> 7) & 127) + 0.5f;
    centres.at<float>(i, 2) = 2.0f * (i & 127) + 0.5f;
  }
  cv::Mat out;
  for (auto _ : st) {
    nbc->predict(centres, out);
    benchmark::DoNotOptimize(out.data);
  }
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // one core, like the baselines in NOTES.md
  benchmark::RegisterBenchmark("map/fast", BM_Fast)
      ->Unit(benchmark::kMicrosecond)
      ->Repetitions(15)
      ->ReportAggregatesOnly(true);
  benchmark::RegisterBenchmark("map/fast_no_bound", BM_FastNoBound)
      ->Unit(benchmark::kMicrosecond)
      ->Repetitions(5)
      ->ReportAggregatesOnly(true);
  benchmark::RegisterBenchmark("map/naive_exp", BM_NaiveExp)
      ->Unit(benchmark::kMicrosecond)
      ->Iterations(2)
      ->Repetitions(5)
      ->ReportAggregatesOnly(true);
  benchmark::RegisterBenchmark("map/normal_bayes", BM_NormalBayes)
      ->Unit(benchmark::kMicrosecond)
      ->Iterations(1)
      ->Repetitions(3)
      ->ReportAggregatesOnly(true);
  cp::bench::MedianReporter rep;
  const int rc = cp::bench::runWithRatios(argc, argv, rep);
  rep.printMsTarget("fast 5-color rebuild", "map/fast", 1);
  rep.printRatio("naive/fast", "map/naive_exp", "map/fast", 100);
  rep.printRatio("normal_bayes/fast", "map/normal_bayes", "map/fast", 1000);
  rep.printRatio("naive/fast_no_bound", "map/naive_exp", "map/fast_no_bound", 1);
  return rc;
}
