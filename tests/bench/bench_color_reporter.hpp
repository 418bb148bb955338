// Shared by the bench_color_* executables: a console reporter that remembers
// each benchmark's median real time, so main() can print ratios against the
// baselines measured in the same run. Medians are of CPU time: every benchmark
// is single-threaded, and CPU time is not inflated when other jobs share the
// machine. Register with Repetitions(n) and
// ReportAggregatesOnly(true); all benchmarks must use kMicrosecond.
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>

namespace cp::bench {

class MedianReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
        medians_[r.run_name.function_name] = r.GetAdjustedCPUTime();
  }
  // Median CPU time in microseconds, or < 0 if the benchmark did not run.
  double median(const std::string& name) const {
    auto it = medians_.find(name);
    return it == medians_.end() ? -1.0 : it->second;
  }
  // Prints "<label> median = 0.322 ms (target <= 1 ms) OK".
  void printMsTarget(const char* label, const std::string& bench, double targetMs) const {
    const double t = median(bench);
    if (t <= 0) return;
    std::printf("%s median = %.3f ms (target <= %g ms) %s\n", label, t / 1000, targetMs,
                t <= targetMs * 1000 ? "OK" : "MISSED");
  }
  // Prints "ratio slow/fast = 312.4x (target >= 100x) OK".
  void printRatio(const char* label, const std::string& slow, const std::string& fast, double target) const {
    const double s = median(slow), f = median(fast);
    if (s <= 0 || f <= 0) return;
    const double ratio = s / f;
    std::printf("ratio %s = %.1fx (target >= %gx) %s\n", label, ratio, target, ratio >= target ? "OK" : "MISSED");
  }

 private:
  std::map<std::string, double> medians_;
};

inline int runWithRatios(int argc, char** argv, MedianReporter& rep) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks(&rep);
  std::printf("\n");
  return 0;
}

}  // namespace cp::bench
