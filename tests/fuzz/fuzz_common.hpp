// Shared pieces of the libFuzzer targets (see docs/fuzzing.md).
//
// The parsers' contract is "bad input throws cp::InputError"; a target catches only
// that, so any other exception escapes, std::terminate aborts and libFuzzer keeps the
// input as a crash. Failed oracle checks abort the same way, naming the check.
#pragma once

#include <malloc.h>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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

// glibc maps a 2 MiB block afresh on every allocation and returns it on free, so each
// table a target builds costs 512 page faults, the larger part of an execution in a VM.
// Keeping large blocks on the heap lets them be reused. (The ASan build has its own
// allocator and ignores this; see docs/fuzzing.md, "Speed".)
inline void keepLargeBlocksOnTheHeap() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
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
    std::memset(table.data() + at, p[i], end - at);
    at = end;
  }
}

}  // namespace cp::fuzz
