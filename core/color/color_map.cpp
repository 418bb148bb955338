#include "chromaplan/color/color_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#if defined(__unix__)
#include <sys/mman.h>
#endif

namespace cp::color {

double unknownBound2(const ModelParams& p) {
  if (!(p.unknownBound > 0) || !std::isfinite(p.unknownBound)) return std::numeric_limits<double>::infinity();
  return p.unknownBound * p.unknownBound;
}

// Blocks from this size on are mapped (a ColorMap's table); smaller ones, rare, come from calloc.
constexpr size_t kMapMin = size_t{1} << 20;
// A huge page: a mapped block of whole huge pages is aligned to them and advised to use them.
constexpr size_t kHugePage = size_t{2} << 20;

void* allocateZeroed(size_t bytes) {
#if defined(__unix__)
  if (bytes >= kMapMin && bytes % kHugePage == 0) {
    // One zeroed 2 MB page on first touch instead of up to 512 small-page faults (dear on
    // virtual machines), and one TLB entry for segmentation's scattered table reads.
    // Mapped with a huge page of slack, then trimmed to the aligned block.
    const size_t span = bytes + kHugePage;
    void* raw = mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    char* const lo = static_cast<char*>(raw);
    char* const p = lo + (kHugePage - reinterpret_cast<uintptr_t>(lo) % kHugePage) % kHugePage;
    if (p > lo) munmap(lo, static_cast<size_t>(p - lo));
    if (p + bytes < lo + span) munmap(p + bytes, static_cast<size_t>(lo + span - (p + bytes)));
#if defined(MADV_HUGEPAGE)
    madvise(p, bytes, MADV_HUGEPAGE);  // advice only: small pages if the system has none
#endif
    return p;
  }
  if (bytes >= kMapMin) {
    void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    return p;
  }
#endif
  if (void* p = std::calloc(bytes, 1)) return p;
  throw std::bad_alloc();
}

void freeZeroed(void* p, size_t bytes) noexcept {
#if defined(__unix__)
  if (bytes >= kMapMin) {
    munmap(p, bytes);
    return;
  }
#endif
  std::free(p);
}

void ColorMap::clear() {
  if (anyWhere_) {
    std::fill(table_.begin(), table_.end(), 0);
  } else {
    for (size_t w = 0; w < rowsWritten_.size(); ++w)
      for (uint64_t bits = rowsWritten_[w]; bits; bits &= bits - 1) {
        const size_t r = w * 64 + static_cast<size_t>(__builtin_ctzll(bits));
        std::memset(table_.data() + r * kSide, 0, kSide);
      }
  }
  rowsWritten_.fill(0);
  anyWhere_ = false;
}

namespace {

// A color's Gaussian for map building: covariance D + v v^T (see ModelParams::intensitySpread).
// d2 = sum_c q_c - gamma (sum_c l_c)^2 with q_c = d_c^2 / D_c, l_c = d_c v_c / D_c and
// gamma = 1 / (1 + v'D^-1 v) (Sherman-Morrison); the sums run over Y, Cb, Cr in that order in
// both paths so d2 is bit-identical. With v = 0, l = 0 and gamma = 1: the diagonal model.
struct ColorGauss {
  double mean[3], var[3], ray[3];
  double gamma, gammaYCb;  // the latter for the (Y, Cb) marginal
  double logScore;         // -log sqrt(det(D + v v^T))
};

ColorGauss colorGauss(const ColorModelSet& set, Label label) {
  ColorGauss g;
  const std::array<double, 3> v = set.intensityRay(label);
  double vv[3];
  g.logScore = 0;
  for (int c = 0; c < 3; ++c) {
    g.mean[c] = set.at(label).stats.mean(c);
    g.var[c] = set.variance(label, c);
    g.ray[c] = v[c];
    vv[c] = v[c] * v[c] / g.var[c];
    g.logScore -= 0.5 * std::log(g.var[c]);
  }
  g.gamma = 1.0 / (1.0 + (vv[0] + vv[1] + vv[2]));
  g.gammaYCb = 1.0 / (1.0 + (vv[0] + vv[1]));
  g.logScore -= 0.5 * std::log1p(vv[0] + vv[1] + vv[2]);
  return g;
}

// Rounding slack for the pruning tests only (never for the labelling test itself).
constexpr double kPruneSlack = 1e-9;

// Per-color axis tables. q[ch][i] = (centre(i) - mean)^2 / var and l[ch][i] =
// (centre(i) - mean) * ray / var, computed with the same operations as
// ReferenceEvaluator so d2 is bit-identical in both paths.
struct AxisTables {
  Label label;
  ColorGauss g;
  std::array<std::array<double, ColorMap::kSide>, 3> q, l;
  int lo[3], hi[3];  // cells whose marginal distance on each axis is within the bound (lo > hi: none)
};

std::vector<AxisTables> makeTables(const ColorModelSet& set, double bound2) {
  std::vector<AxisTables> out;
  for (size_t k = 1; k <= set.size(); ++k) {
    const Label label = static_cast<Label>(k);
    if (!set.inMap(label)) continue;
    AxisTables t;
    t.label = label;
    t.g = colorGauss(set, label);
    for (int c = 0; c < 3; ++c) {
      const double mean = t.g.mean[c], var = t.g.var[c], marginal = var + t.g.ray[c] * t.g.ray[c];
      t.lo[c] = ColorMap::kSide;
      t.hi[c] = -1;
      for (int i = 0; i < ColorMap::kSide; ++i) {
        const double d = ColorMap::cellCentre(i) - mean;
        t.q[c][i] = d * d / var;
        t.l[c][i] = d * t.g.ray[c] / var;
        // A point within the ellipsoid lies within the bound of every marginal.
        if (d * d / marginal <= bound2 * (1 + kPruneSlack)) {
          t.lo[c] = std::min(t.lo[c], i);
          t.hi[c] = std::max(t.hi[c], i);
        }
      }
    }
    if (t.lo[0] <= t.hi[0] && t.lo[1] <= t.hi[1] && t.lo[2] <= t.hi[2]) out.push_back(t);
  }
  return out;
}

}  // namespace

void buildColorMap(const ColorModelSet& set, ColorMap& map) {
  const double bound2 = unknownBound2(set.params);
  const std::vector<AxisTables> tables = makeTables(set, bound2);
  map.clear();
  if (tables.empty()) return;

  constexpr int N = ColorMap::kSide;
  std::array<double, N> best;
  std::array<Label, N> lab;
  std::array<int, kMaxColors> cand;
  std::array<double, kMaxColors> partial, partialRay;

  for (int iy = 0; iy < N; ++iy) {
    for (int icb = 0; icb < N; ++icb) {
      // Colors whose (y, cb) marginal distance already exceeds the bound cannot
      // win anywhere in this row: d2 over the row is at least that distance.
      int nc = 0, rowLo = N, rowHi = -1;
      for (int k = 0; k < static_cast<int>(tables.size()); ++k) {
        const AxisTables& t = tables[k];
        if (iy < t.lo[0] || iy > t.hi[0] || icb < t.lo[1] || icb > t.hi[1]) continue;
        const double s = t.q[0][iy] + t.q[1][icb], lp = t.l[0][iy] + t.l[1][icb];
        if (!(s - t.g.gammaYCb * (lp * lp) <= bound2 * (1 + kPruneSlack) + kPruneSlack)) continue;
        cand[nc] = k;
        partialRay[nc] = lp;
        partial[nc++] = s;
        rowLo = std::min(rowLo, t.lo[2]);
        rowHi = std::max(rowHi, t.hi[2]);
      }
      if (nc == 0) continue;
      for (int i = rowLo; i <= rowHi; ++i) {
        best[i] = -std::numeric_limits<double>::infinity();
        lab[i] = 0;
      }
      // Colors are visited in label order with a strict '>' so exact ties keep the lowest label.
      for (int j = 0; j < nc; ++j) {
        const AxisTables& t = tables[cand[j]];
        const double s = partial[j], lp = partialRay[j], gamma = t.g.gamma;
        const double* q = t.q[2].data();
        const double* l = t.l[2].data();
        for (int i = t.lo[2]; i <= t.hi[2]; ++i) {
          const double L = lp + l[i];
          const double d2 = (s + q[i]) - gamma * (L * L);
          const double score = t.g.logScore - 0.5 * d2;
          const bool take = (d2 <= bound2) & (score > best[i]);
          best[i] = take ? score : best[i];
          lab[i] = take ? t.label : lab[i];
        }
      }
      std::memcpy(map.row(iy, icb) + rowLo, lab.data() + rowLo, static_cast<size_t>(rowHi - rowLo + 1));
    }
  }
}

ReferenceEvaluator::ReferenceEvaluator(const ColorModelSet& set) : bound2_(unknownBound2(set.params)) {
  const double twoPi15 = std::pow(2.0 * M_PI, 1.5);
  for (size_t k = 1; k <= set.size(); ++k) {
    const Label label = static_cast<Label>(k);
    if (!set.inMap(label)) continue;
    const ColorGauss cg = colorGauss(set, label);
    Gauss g;
    g.label = label;
    double sigmaProd = 1.0;
    for (int c = 0; c < 3; ++c) {
      g.mean[c] = cg.mean[c];
      g.var[c] = cg.var[c];
      g.ray[c] = cg.ray[c];
      sigmaProd *= std::sqrt(g.var[c]);
    }
    g.gamma = cg.gamma;
    g.logScore = cg.logScore;
    g.norm = std::sqrt(g.gamma) / (twoPi15 * sigmaProd);  // det = prod var / gamma
    colors_.push_back(g);
  }
}

Label ReferenceEvaluator::label(int iy, int icb, int icr, double* margin) const {
  const double x[3] = {ColorMap::cellCentre(iy), ColorMap::cellCentre(icb), ColorMap::cellCentre(icr)};
  Label bestLabel = 0;
  double bestP = -1, secondP = -1;
  // Fallback ranking in the log domain, only used when every p underflows to 0.
  double bestLog = -std::numeric_limits<double>::infinity(), secondLog = bestLog;
  Label bestLogLabel = 0;
  int qualified = 0;
  for (const Gauss& g : colors_) {
    double q[3], l[3];
    for (int c = 0; c < 3; ++c) {
      const double d = x[c] - g.mean[c];
      q[c] = d * d / g.var[c];
      l[c] = d * g.ray[c] / g.var[c];
    }
    const double L = (l[0] + l[1]) + l[2];
    const double d2 = ((q[0] + q[1]) + q[2]) - g.gamma * (L * L);
    if (!(d2 <= bound2_)) continue;
    ++qualified;
    const double p = g.norm * std::exp(-0.5 * d2);  // Eq. 2
    if (p > bestP) {
      secondP = bestP;
      bestP = p;
      bestLabel = g.label;
    } else if (p > secondP) {
      secondP = p;
    }
    const double lg = g.logScore - 0.5 * d2;
    if (lg > bestLog) {
      secondLog = bestLog;
      bestLog = lg;
      bestLogLabel = g.label;
    } else if (lg > secondLog) {
      secondLog = lg;
    }
  }
  const bool underflow = qualified > 0 && bestP <= 0;
  if (margin) {
    if (qualified < 2)
      *margin = std::numeric_limits<double>::infinity();
    else if (underflow || secondP <= 0)
      *margin = underflow ? bestLog - secondLog : std::numeric_limits<double>::infinity();
    else
      *margin = std::log(bestP) - std::log(secondP);
  }
  return underflow ? bestLogLabel : bestLabel;
}

void buildColorMapReference(const ColorModelSet& set, ColorMap& map) {
  ReferenceEvaluator ref(set);
  for (int iy = 0; iy < ColorMap::kSide; ++iy)
    for (int icb = 0; icb < ColorMap::kSide; ++icb)
      for (int icr = 0; icr < ColorMap::kSide; ++icr) map.cell(iy, icb, icr) = ref.label(iy, icb, icr);
}

void overlayMap(const ColorMap& top, const ColorMap& under, const std::vector<bool>& hidden, ColorMap& out) {
  const uint8_t* t = top.data();
  const uint8_t* u = under.data();
  uint8_t* o = out.data();
  for (size_t i = 0; i < ColorMap::kCells; ++i) {
    const Label k = u[i];
    const bool keep = k != 0 && (static_cast<size_t>(k) > hidden.size() || !hidden[k - 1]);
    o[i] = t[i] ? t[i] : (keep ? k : 0);
  }
}

}  // namespace cp::color
