// Connected regions of a segmented 640x480 frame: RLE + union-find over all
// colors at once vs cv::connectedComponentsWithStats run once per color.
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "bench_color_reporter.hpp"
#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/color/regions.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/synthetic.hpp"

using namespace cp::color;

namespace {

struct Fixture {
  MapBundle bundle = bundleFromSet(soccerModelSet());
  cv::Mat labels = segment(bundle.map, syntheticScene(bundle.set, {640, 480}, 7));
};
const Fixture& fx() {
  static const Fixture f;
  return f;
}

void BM_Rle(benchmark::State& st) {
  for (auto _ : st) {
    auto regions = findRegions(fx().labels, 8);
    benchmark::DoNotOptimize(regions.data());
  }
}

void BM_OpenCv(benchmark::State& st) {
  cv::Mat mask, lab, stats, cent;
  for (auto _ : st) {
    for (int k = 1; k <= static_cast<int>(fx().bundle.set.size()); ++k) {
      cv::compare(fx().labels, k, mask, cv::CMP_EQ);
      cv::connectedComponentsWithStats(mask, lab, stats, cent, 8, CV_32S);
      benchmark::DoNotOptimize(stats.data);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  benchmark::RegisterBenchmark("regions/rle_unionfind", BM_Rle)
      ->Unit(benchmark::kMicrosecond)
      ->Repetitions(15)
      ->ReportAggregatesOnly(true);
  benchmark::RegisterBenchmark("regions/opencv_per_color", BM_OpenCv)
      ->Unit(benchmark::kMicrosecond)
      ->Repetitions(15)
      ->ReportAggregatesOnly(true);
  cp::bench::MedianReporter rep;
  const int rc = cp::bench::runWithRatios(argc, argv, rep);
  std::printf("regions found: %zu\n", findRegions(fx().labels, 8).size());
  rep.printRatio("opencv/rle", "regions/opencv_per_color", "regions/rle_unionfind", 1.0);
  return rc;
}
