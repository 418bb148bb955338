// Segmentation of a 640x480 YCbCr frame through the color map vs five
// cv::inRange boxes combined into a label image. Prints Mpixel/s and the ratio.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "bench_color_reporter.hpp"
#include "chromaplan/color/cmvision_io.hpp"
#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/synthetic.hpp"

using namespace cp::color;

namespace {

struct Fixture {
  MapBundle bundle = bundleFromSet(soccerModelSet());
  cv::Mat frame = syntheticScene(bundle.set, {640, 480}, 7);
};
const Fixture& fx() {
  static const Fixture f;
  return f;
}

void BM_Lut(benchmark::State& st) {
  cv::Mat labels(480, 640, CV_8UC1);
  for (auto _ : st) {
    segment(fx().bundle.map, fx().frame, labels);
    benchmark::DoNotOptimize(labels.data);
  }
}

void BM_InRange(benchmark::State& st) {
  // The boxes are the CMVision export of the same colors (mean +- 2 sigma).
  std::vector<YuvBox> boxes;
  for (size_t k = 1; k <= fx().bundle.set.size(); ++k)
    boxes.push_back(boxForColor(fx().bundle, static_cast<Label>(k), 2.0));
  cv::Mat labels(480, 640, CV_8UC1), mask(480, 640, CV_8UC1);
  for (auto _ : st) {
    labels.setTo(0);
    // Highest label first so the lowest-numbered color wins overlaps, as in CMVision.
    for (int k = static_cast<int>(boxes.size()); k >= 1; --k) {
      const YuvBox& b = boxes[k - 1];
      cv::inRange(fx().frame, cv::Scalar(b.lo[0], b.lo[1], b.lo[2]), cv::Scalar(b.hi[0], b.hi[1], b.hi[2]), mask);
      labels.setTo(k, mask);
    }
    benchmark::DoNotOptimize(labels.data);
  }
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  benchmark::RegisterBenchmark("segment/lut", BM_Lut)
      ->Unit(benchmark::kMicrosecond)
      ->Repetitions(15)
      ->ReportAggregatesOnly(true);
  benchmark::RegisterBenchmark("segment/inrange5", BM_InRange)
      ->Unit(benchmark::kMicrosecond)
      ->Repetitions(15)
      ->ReportAggregatesOnly(true);
  cp::bench::MedianReporter rep;
  const int rc = cp::bench::runWithRatios(argc, argv, rep);
  const double lut = rep.median("segment/lut");
  if (lut > 0) {
    const double mpx = 640.0 * 480.0 / lut;  // pixels per microsecond = Mpixel/s
    std::printf("segment 640x480 = %.3f ms, %.0f Mpixel/s (target >= 800) %s\n", lut / 1000, mpx,
                mpx >= 800 ? "OK" : "MISSED");
  }
  rep.printRatio("inrange5/lut", "segment/inrange5", "segment/lut", 2.5);
  return rc;
}
