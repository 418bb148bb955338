// The 128x128x128 color map (7 bits per channel, one label byte per cell) and
// its construction from a ColorModelSet.
//
// Cell (iy, icb, icr) holds channel values {2i, 2i+1}; it is represented by its
// centre 2i + 0.5. Its label is the MAP color (equal priors, Eq. 2) among the
// colors whose Mahalanobis distance at the centre is <= params.unknownBound,
// else 0. Exact ties go to the lowest label.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

#include "chromaplan/color/color_model.hpp"

namespace cp::color {

// Zero-filled memory whose pages the system supplies on first touch (anonymous mmap where
// there is one, else calloc); freed with the same size. calloc alone is not enough: once a
// 2 MB block has been freed, glibc raises its mmap threshold and serves later callocs from
// the heap, zeroing all of it (10 MB per planner, a few percent of a learning run).
void* allocateZeroed(size_t bytes);
void freeZeroed(void* p, size_t bytes) noexcept;

// The table's storage: zero pages from allocateZeroed, and value-initialisation (the table's
// only size-setting construction) leaves them as they are. A 2 MB table's pages are then
// touched only where something writes: a planner holds five maps (three only for relearning),
// and zeroing them all up front cost a third of a learning run (page faults;
// tests/bench/bench_learning_run).
template <class T>
struct ZeroedAllocator {
  using value_type = T;
  ZeroedAllocator() = default;
  template <class U>
  ZeroedAllocator(const ZeroedAllocator<U>&) noexcept {}
  T* allocate(size_t n) {
    if (n > SIZE_MAX / sizeof(T)) throw std::bad_alloc();
    return static_cast<T*>(allocateZeroed(n * sizeof(T)));
  }
  void deallocate(T* p, size_t n) noexcept { freeZeroed(p, n * sizeof(T)); }
  template <class U>
  void construct(U*) noexcept {}  // allocateZeroed's memory is already zero
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
  template <class U>
  bool operator==(const ZeroedAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const ZeroedAllocator<U>&) const noexcept {
    return false;
  }
};

class ColorMap {
 public:
  static constexpr int kSide = 128;
  static constexpr size_t kCells = size_t{1} << 21;  // 2,097,152

  // Every cell 0 (unknown); the table is never resized, so the no-op construct() above only
  // ever sees allocateZeroed's memory.
  ColorMap() : table_(kCells) {}

  static size_t index(uint8_t y, uint8_t cb, uint8_t cr) {
    return (size_t{y} >> 1 << 14) | (size_t{cb} >> 1 << 7) | (size_t{cr} >> 1);
  }
  static size_t cellIndex(int iy, int icb, int icr) {
    return (static_cast<size_t>(iy) << 14) | (static_cast<size_t>(icb) << 7) | static_cast<size_t>(icr);
  }
  // The channel value that represents cell i (see header comment).
  static double cellCentre(int i) { return 2.0 * i + 0.5; }

  Label lookup(uint8_t y, uint8_t cb, uint8_t cr) const { return table_[index(y, cb, cr)]; }
  // Writable access (cell, data) may write anywhere: the next clear() zeros the whole table.
  Label& cell(int iy, int icb, int icr) {
    anyWhere_ = true;
    return table_[cellIndex(iy, icb, icr)];
  }
  Label cell(int iy, int icb, int icr) const { return table_[cellIndex(iy, icb, icr)]; }
  // The kSide cells (iy, icb, 0..kSide-1) for writing; only this row is marked as written.
  uint8_t* row(int iy, int icb) {
    const size_t start = cellIndex(iy, icb, 0), r = start / kSide;
    rowsWritten_[r / 64] |= uint64_t{1} << (r % 64);
    return table_.data() + start;
  }

  uint8_t* data() {
    anyWhere_ = true;
    return table_.data();
  }
  const uint8_t* data() const { return table_.data(); }
  // Every cell 0. Zeros only the rows written through row() since the last clear, unless
  // cell() or data() gave write access: the planner rebuilds its maps many times a run,
  // and a whole 2 MB fill each time (plus first-touch page faults of zero pages
  // nothing else writes) cost about a twentieth of a learning run.
  void clear();
  bool operator==(const ColorMap& o) const { return table_ == o.table_; }
  bool operator!=(const ColorMap& o) const { return !(*this == o); }

 private:
  std::vector<uint8_t, ZeroedAllocator<uint8_t>> table_;
  std::array<uint64_t, kSide * kSide / 64> rowsWritten_{};  // one bit per (iy, icb) row
  bool anyWhere_ = false;
};

// Fast rebuild (UpdateColorMap): separable per-axis tables
//   d2_k = qY_k[iy] + qCb_k[icb] + qCr_k[icr] - gamma_k (lY_k[iy] + lCb_k[icb] + lCr_k[icr])^2,
//   score_k = -log sqrt(det Sigma_k) - d2_k / 2,
// (the l terms are the intensity ray's, ModelParams::intensitySpread; zero without it),
// visiting only cells inside each color's unknown-bound box. Labels are
// identical to ReferenceEvaluator except where two colors' log-likelihoods differ
// by rounding noise (see docs/color-maps.md, "Ties").
void buildColorMap(const ColorModelSet& set, ColorMap& map);

// Straightforward per-cell evaluation of Eq. 2 with exp(): the definition the
// fast path is tested against, and the naive benchmark baseline.
class ReferenceEvaluator {
 public:
  explicit ReferenceEvaluator(const ColorModelSet& set);
  // Label of one cell. If margin != nullptr it receives log(p_best) - log(p_second)
  // over the colors within the bound (infinity if fewer than two qualify).
  Label label(int iy, int icb, int icr, double* margin = nullptr) const;
  // d^2 bound in effect (infinity if disabled).
  double boundSquared() const { return bound2_; }

 private:
  struct Gauss {
    Label label;
    double mean[3], var[3], ray[3];  // covariance diag(var) + ray ray^T
    double gamma;                    // 1 / (1 + ray' diag(var)^-1 ray)
    double norm;                     // 1 / ((2 pi)^1.5 sqrt(det))
    double logScore;                 // -log sqrt(det): fallback when exp() underflows
  };
  std::vector<Gauss> colors_;
  double bound2_;
};

void buildColorMapReference(const ColorModelSet& set, ColorMap& map);

// Relearning after a change of light: `top`'s label where it has one, else
// `under`'s - unless that label is hidden (hidden[label - 1]: a color already
// relearnt, whose old cells must not keep its name). The old map stays in use
// for the colors not relearnt yet.
void overlayMap(const ColorMap& top, const ColorMap& under, const std::vector<bool>& hidden, ColorMap& out);

// Bound on d^2 implied by params (infinity if the bound is disabled).
double unknownBound2(const ModelParams& params);

}  // namespace cp::color
