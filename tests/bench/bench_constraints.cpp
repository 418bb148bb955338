// The constraint check (rule 1 on a spatial grid, rule 2 by sorted dimensions) against the
// every-pair loop it replaced (checkConstraintsPairwise), in the same run: on worlds of
// two-band beacons like the probe's (2,000 beacons took 5.5 s, 20,000 over 3 minutes) and on
// a mixed world where rule 2 applies. Prints the pairwise/grid ratios.
#include <benchmark/benchmark.h>

#include <map>
#include <utility>

#include "bench_color_reporter.hpp"
#include "chromaplan/sim/sim_worlds.hpp"
#include "chromaplan/world/constraints.hpp"

namespace {

const cp::World& world(int n, bool mixed) {
  static std::map<std::pair<int, bool>, cp::World> cache;
  auto it = cache.find({n, mixed});
  if (it == cache.end())
    it = cache.emplace(std::make_pair(n, mixed), cp::sim::makeCrowdedWorld(n, 7, 1.0, mixed)).first;
  return it->second;
}

void run(benchmark::State& state, int n, bool mixed, bool grid) {
  const cp::World& w = world(n, mixed);
  size_t violations = 0;
  for (auto _ : state) {
    const auto v = grid ? cp::checkConstraints(w) : cp::checkConstraintsPairwise(w);
    violations = v.size();
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["violations"] = static_cast<double>(violations);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * n);
}

}  // namespace

int main(int argc, char** argv) {
  struct Case {
    const char* name;
    int n;
    bool mixed, grid;
    int repetitions;
  };
  const Case cases[] = {
      {"constraints/grid_beacons_2000", 2000, false, true, 9},
      {"constraints/pairwise_beacons_2000", 2000, false, false, 3},
      {"constraints/grid_mixed_2000", 2000, true, true, 9},
      {"constraints/pairwise_mixed_2000", 2000, true, false, 3},
      {"constraints/grid_beacons_20000", 20000, false, true, 3},
      {"constraints/grid_beacons_100000", 100000, false, true, 3},
  };
  for (const Case& c : cases)
    benchmark::RegisterBenchmark(c.name, [c](benchmark::State& s) { run(s, c.n, c.mixed, c.grid); })
        ->Unit(benchmark::kMicrosecond)
        ->Repetitions(c.repetitions)
        ->ReportAggregatesOnly(true);
  cp::bench::MedianReporter rep;
  const int rc = cp::bench::runWithRatios(argc, argv, rep);
  rep.printRatio("pairwise/grid, 2000 beacons", "constraints/pairwise_beacons_2000", "constraints/grid_beacons_2000",
                 10);
  rep.printRatio("pairwise/grid, 2000 mixed", "constraints/pairwise_mixed_2000", "constraints/grid_mixed_2000", 2);
  // Near-linear: ten times the beacons should cost about ten times as much, not a hundred.
  rep.printRatio("grid 20000/2000 beacons", "constraints/grid_beacons_20000", "constraints/grid_beacons_2000", 1);
  return rc;
}
