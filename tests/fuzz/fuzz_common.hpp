// Shared pieces of the libFuzzer targets (see docs/fuzzing.md).
//
// The parsers' contract is "bad input throws cp::InputError"; a target catches only
// that, so any other exception escapes, std::terminate aborts and libFuzzer keeps the
// input as a crash. Failed oracle checks abort the same way, naming the check.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

namespace cp::fuzz {

[[noreturn]] inline void oracleFailed(const char* what, const std::exception& e) {
  std::fprintf(stderr, "fuzz oracle failed: %s: %s\n", what, e.what());
  std::abort();
}
[[noreturn]] inline void oracleFailed(const char* what) {
  std::fprintf(stderr, "fuzz oracle failed: %s\n", what);
  std::abort();
}

// The color tables (.col, .cpmap) hold 2 MiB, far more than a mutator can handle
// usefully, so those targets take the table run-length encoded: groups of 3 bytes
// (label, run length - 1 as u16 little-endian) fill the cells in order; cells after
// the last group are 0, and a trailing partial group is ignored.
inline void expandTable(const uint8_t* p, size_t n, std::vector<uint8_t>& table, size_t cells) {
  table.assign(cells, 0);
  size_t at = 0;
  for (size_t i = 0; i + 3 <= n && at < cells; i += 3) {
    const size_t run = (static_cast<size_t>(p[i + 1]) | static_cast<size_t>(p[i + 2]) << 8) + 1;
    const size_t end = at + run < cells ? at + run : cells;
    for (; at < end; ++at) table[at] = p[i];
  }
}

}  // namespace cp::fuzz
