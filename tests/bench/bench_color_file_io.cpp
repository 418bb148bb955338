// Map file I/O: the CRC-32 every .cpmap load and save computes over its 2 MiB,
// slicing-by-8 (util/crc32) against the byte-at-a-time table loop it replaced, and
// a whole .cpmap encode + decode. Prints ratios measured in this run.
#include <array>
#include <cstdio>
#include <vector>

#include "bench_color_reporter.hpp"
#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/util/crc32.hpp"

namespace {

using cp::color::ColorMap;

std::vector<uint8_t> tableBytes() {
  std::vector<uint8_t> t(ColorMap::kCells);
  for (size_t i = 0; i < t.size(); ++i) t[i] = static_cast<uint8_t>((i * 2654435761u) >> 29);
  return t;
}

// The previous implementation: one 256-entry table, one byte per step.
uint32_t crc32Bytewise(const uint8_t* p, size_t n) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  uint32_t crc = ~0u;
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}

void BM_CrcBytewise(benchmark::State& st) {
  const std::vector<uint8_t> t = tableBytes();
  for (auto _ : st) benchmark::DoNotOptimize(crc32Bytewise(t.data(), t.size()));
}

void BM_Crc(benchmark::State& st) {
  const std::vector<uint8_t> t = tableBytes();
  for (auto _ : st) benchmark::DoNotOptimize(cp::crc32(t.data(), t.size()));
}

void BM_CpmapRoundTrip(benchmark::State& st) {
  cp::color::MapBundle b;
  b.set.add("green", {0, 160, 0});
  b.set.add("white", {255, 255, 255});
  const std::vector<uint8_t> t = tableBytes();
  for (size_t i = 0; i < t.size(); ++i) b.map.data()[i] = t[i] % 3;
  for (auto _ : st) {
    const cp::color::MapBundle back = cp::color::decodeCpmap(cp::color::encodeCpmap(b), "bench");
    benchmark::DoNotOptimize(back.map.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& [name, fn] :
       {std::pair{"file_io/crc32_bytewise", BM_CrcBytewise}, std::pair{"file_io/crc32", BM_Crc},
        std::pair{"file_io/cpmap_round_trip", BM_CpmapRoundTrip}})
    benchmark::RegisterBenchmark(name, fn)->Unit(benchmark::kMicrosecond)->Repetitions(9)->ReportAggregatesOnly(true);
  cp::bench::MedianReporter rep;
  const int rc = cp::bench::runWithRatios(argc, argv, rep);
  rep.printRatio("crc32 bytewise/slicing-by-8", "file_io/crc32_bytewise", "file_io/crc32", 2);
  return rc;
}
