#include "chromaplan/color/labelled_learning.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <limits>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/math.hpp"

namespace cp::color {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Prepared {
  std::array<WeightedSamples, kFolds> fold;
  WeightedSamples all;
  uint64_t rejected = 0;
  // Cross-validation runs on cell-quantized values (quantizeToCells): the
  // folds with enough pixels to score a model on, each one's pixels and its complement.
  std::vector<int> usable;
  std::array<WeightedSamples, kFolds> cvFold, allBut;
};

constexpr uint64_t kMinFoldPixels = 30;

// The paper's rejection against an earlier color's independent Gaussian.
struct Rejector {
  std::array<double, 3> mean, var;
  bool near(const std::array<uint8_t, 3>& v, double t2) const {
    double d2 = 0;
    for (int c = 0; c < 3; ++c) d2 += (v[c] - mean[c]) * (v[c] - mean[c]) / var[c];
    return d2 < t2;
  }
};

WeightedSamples withoutNear(const WeightedSamples& s, const std::vector<Rejector>& earlier, double t2,
                            uint64_t& rejected) {
  WeightedSamples out;
  for (size_t i = 0; i < s.value.size(); ++i) {
    bool drop = false;
    for (const Rejector& r : earlier) drop = drop || r.near(s.value[i], t2);
    if (drop) {
      rejected += s.count[i];
      continue;
    }
    out.value.push_back(s.value[i]);
    out.count.push_back(s.count[i]);
    out.total += s.count[i];
  }
  return out;
}

// Weighted quantile of the color's own log-densities: the bound's level.
double ownLogDensityQuantile(const DensityModel& m, const WeightedSamples& s, double share) {
  std::vector<std::pair<double, uint32_t>> l;
  l.reserve(s.value.size());
  for (size_t i = 0; i < s.value.size(); ++i)
    l.emplace_back(m.logDensity(s.value[i][0], s.value[i][1], s.value[i][2]), s.count[i]);
  std::sort(l.begin(), l.end());
  const double want = share * static_cast<double>(s.total);
  double cum = 0;
  for (const auto& [ld, n] : l) {
    cum += n;
    if (cum > want) return ld;
  }
  return l.empty() ? kInf : l.back().first;
}

// The log-density below which a cell is outside the color's bound (see header).
double boundLevel(const DensityModel& m, const WeightedSamples& own, double bound, double outsideShare) {
  if (m.kind() == ModelKind::kIndependent || m.kind() == ModelKind::kFull) {
    const auto& mu = m.mean();
    return m.logDensity(mu[0], mu[1], mu[2]) - 0.5 * bound * bound;
  }
  return ownLogDensityQuantile(m, own, outsideShare);
}

// The first color with a model (its prior is the one the others must equal).
size_t active0(const std::vector<std::optional<DensityModel>>& model) {
  for (size_t k = 1; k < model.size(); ++k)
    if (model[k]) return k;
  return 0;
}

struct Candidate {
  ModelKind kind;
  int components;
};

std::vector<Candidate> candidatesFor(const std::optional<ModelKind>& forced, int forcedComponents) {
  if (forced) return {{*forced, *forced == ModelKind::kMixture ? forcedComponents : 1}};
  return {{ModelKind::kIndependent, 1}, {ModelKind::kFull, 1},    {ModelKind::kMixture, 2},
          {ModelKind::kMixture, 3},     {ModelKind::kMixture, 4}, {ModelKind::kHistogram, 1}};
}

DensityModel fitKind(const Candidate& c, const WeightedSamples& s, FitOptions fit) {
  fit.mixtureComponents = c.components;
  return DensityModel::fit(c.kind, s, fit);
}

// The kind fitted to every usable fold's complement (none where it has too few pixels).
// Folds are fitted side by side; each fit depends only on its own pixels, so
// the result is the same for any number of threads.
std::vector<std::optional<DensityModel>> foldModels(const Candidate& c, const Prepared& p, const FitOptions& fit) {
  std::vector<std::optional<DensityModel>> out(kFolds);
  std::vector<std::future<DensityModel>> jobs(kFolds);
  for (int f : p.usable)
    if (static_cast<int64_t>(p.allBut[f].total) >= minSamples(c.kind, c.components))
      jobs[f] = std::async(std::launch::async, [&c, &p, &fit, f] { return fitKind(c, p.allBut[f], fit); });
  for (int f = 0; f < kFolds; ++f)
    if (jobs[f].valid()) out[f] = jobs[f].get();
  return out;
}

// Mean log-likelihood of every usable fold's pixels under the model fitted
// without them; NaN unless every usable fold could be scored (so that all
// candidates are compared on the same pixels).
double crossValidatedLogLikelihood(const std::vector<std::optional<DensityModel>>& fm, const Prepared& p) {
  double sum = 0;
  uint64_t n = 0;
  for (int f : p.usable) {
    if (!fm[f]) return std::numeric_limits<double>::quiet_NaN();
    sum += fm[f]->meanLogLikelihood(p.cvFold[f]) * static_cast<double>(p.cvFold[f].total);
    n += p.cvFold[f].total;
  }
  return n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN();
}

// Pixels of new frames lie further out than the fitted ones (other light,
// other exposure). Cross-validation measures how much: each held-out pixel's
// log-density under the model fitted without it, minus that model's bound
// level. The bound is lowered by the amount that keeps the same share of
// held-out pixels inside as of a Gaussian's own pixels (0 if they need none).
double heldOutWidening(const std::vector<std::optional<DensityModel>>& fm, const Prepared& p, double bound,
                       double outsideShare) {
  std::vector<std::pair<double, uint32_t>> margin;
  uint64_t n = 0;
  for (int f : p.usable) {
    if (!fm[f]) continue;
    const double lvl = boundLevel(*fm[f], p.allBut[f], bound, outsideShare);
    const WeightedSamples& h = p.cvFold[f];
    for (size_t i = 0; i < h.value.size(); ++i)
      margin.emplace_back(fm[f]->logDensity(h.value[i][0], h.value[i][1], h.value[i][2]) - lvl, h.count[i]);
    n += h.total;
  }
  if (margin.empty()) return 0;
  std::sort(margin.begin(), margin.end());
  const double want = outsideShare * static_cast<double>(n);
  double cum = 0;
  for (const auto& [m, cnt] : margin) {
    cum += cnt;
    if (cum > want) return std::max(0.0, -m);
  }
  return 0;
}

}  // namespace

void buildDensityMap(const std::vector<DensityMapClass>& classes, ColorMap& map) {
  map.clear();
  uint8_t* out = map.data();
  for (int iy = 0; iy < ColorMap::kSide; ++iy)
    for (int icb = 0; icb < ColorMap::kSide; ++icb)
      for (int icr = 0; icr < ColorMap::kSide; ++icr) {
        const double y = ColorMap::cellCentre(iy), cb = ColorMap::cellCentre(icb), cr = ColorMap::cellCentre(icr);
        double best = -kInf;
        Label label = 0;
        for (const DensityMapClass& c : classes) {
          const double ld = c.model->logDensity(y, cb, cr);
          if (c.label != 0 && ld < c.level) continue;
          const double score = c.logPrior + ld;
          if (score > best) best = score, label = c.label;
        }
        out[ColorMap::cellIndex(iy, icb, icr)] = label;
      }
}

double chi2Cdf3(double x) {
  if (!(x > 0)) return 0;
  return std::erf(std::sqrt(x / 2)) - std::sqrt(2 * x / kPi) * std::exp(-x / 2);
}

LabelledLearnResult learnFromLabelledPixels(const LabelledInput& in, const LabelledLearnOptions& opt) {
  if (in.samples.size() != in.colors.size() + 1 || in.display.size() != in.colors.size())
    throw std::invalid_argument("learnFromLabelledPixels: samples must hold the negative class and every color");
  const auto t0 = std::chrono::steady_clock::now();
  LabelledLearnResult r;
  const double bound = opt.unknownBound;
  r.set.params.unknownBound = bound;
  r.set.params.varianceFloor = opt.fit.varianceFloor;
  const size_t n = in.colors.size();

  // Class k = 1..n are the colors, class 0 the negative pixels; colors are
  // prepared in label order so that the optional rejection sees earlier ones.
  std::vector<Prepared> prep(n + 1);
  std::vector<Rejector> earlier;
  const double t2 = opt.rejectDistance * opt.rejectDistance;
  for (size_t k = 0; k <= n; ++k) {
    Prepared& p = prep[k];
    for (int f = 0; f < kFolds; ++f) {
      p.fold[f] = in.samples[k].fold[f].samples();
      if (k > 0 && opt.rejectDistance > 0) p.fold[f] = withoutNear(p.fold[f], earlier, t2, p.rejected);
      p.all = mergeSamples(p.all, p.fold[f]);
    }
    for (int f = 0; f < kFolds; ++f) p.cvFold[f] = quantizeToCells(p.fold[f]);
    for (int f = 0; f < kFolds; ++f) {
      if (p.fold[f].total < kMinFoldPixels) continue;
      p.usable.push_back(f);
      for (int g = 0; g < kFolds; ++g)
        if (g != f) p.allBut[f] = mergeSamples(p.allBut[f], p.cvFold[g]);
    }
    if (p.usable.size() < 2) p.usable.clear();  // one fold cannot be held out against the others
    if (k > 0 && p.all.total >= static_cast<uint64_t>(minSamples(ModelKind::kIndependent))) {
      const DensityModel g = DensityModel::fit(ModelKind::kIndependent, p.all, opt.fit);
      Rejector rj{g.mean(), g.variance()};
      for (double& v : rj.var) v = std::max(v, opt.fit.varianceFloor);
      earlier.push_back(rj);
    }
  }

  // Priors over the classes that take part (enough pixels).
  std::vector<bool> used(n + 1);
  for (size_t k = 0; k <= n; ++k)
    used[k] = prep[k].all.total >= static_cast<uint64_t>(minSamples(ModelKind::kIndependent));
  std::vector<double> prior(n + 1, 0.0);
  auto nameOf = [&](size_t k) { return k ? in.colors[k - 1] : std::string("unknown"); };
  double priorSum = 0;
  for (size_t k = 0; k <= n; ++k) {
    if (!used[k]) continue;
    switch (opt.priors) {
      case LabelledLearnOptions::Priors::kCounts:
        prior[k] = static_cast<double>(prep[k].all.total);
        break;
      case LabelledLearnOptions::Priors::kEqual:
        prior[k] = 1;
        break;
      case LabelledLearnOptions::Priors::kGiven: {
        const auto it = opt.givenPriors.find(nameOf(k));
        if (it == opt.givenPriors.end()) throw InputError("--priors: no prior given for '" + nameOf(k) + "'");
        if (!(it->second > 0) || !std::isfinite(it->second))
          throw InputError("--priors: the prior of '" + nameOf(k) + "' must be a number > 0");
        prior[k] = it->second;
        break;
      }
    }
    priorSum += prior[k];
  }
  for (double& p : prior) p /= priorSum > 0 ? priorSum : 1;

  // One model per class, chosen by held-out likelihood unless forced.
  std::vector<std::optional<DensityModel>> model(n + 1);
  std::vector<double> level(n + 1, -kInf);  // log-density bound (-inf: none)
  const bool bounded = bound > 0 && std::isfinite(bound);
  const double outsideShare = bounded ? 1 - chi2Cdf3(bound * bound) : 0;
  for (size_t k = 0; k <= n; ++k) {
    LabelledColorReport rep;
    rep.name = nameOf(k);
    rep.pixels = prep[k].all.total;
    rep.rejected = prep[k].rejected;
    rep.prior = prior[k];
    std::optional<ModelKind> forced = opt.forceAll;
    if (const auto it = opt.forcedKind.find(rep.name); it != opt.forcedKind.end()) forced = it->second;
    rep.forced = forced.has_value();
    if (used[k]) {
      const Prepared& p = prep[k];
      Candidate best{ModelKind::kIndependent, 1};
      std::vector<std::optional<DensityModel>> bestFolds;  // the chosen kind fitted without each fold
      if (forced) {
        best = candidatesFor(forced, opt.fit.mixtureComponents).front();
        if (static_cast<int64_t>(p.all.total) < minSamples(best.kind, best.components))
          throw InputError("color '" + rep.name + "': " + std::to_string(p.all.total) + " pixels, but a " +
                           modelKindName(best.kind) + " model needs at least " +
                           std::to_string(minSamples(best.kind, best.components)));
        rep.choice = "forced";
        bestFolds = foldModels(best, p, opt.fit);
      } else if (p.usable.empty()) {
        rep.choice = "too few held-out pixels to compare kinds";
      } else {
        double bestLl = -kInf;
        for (const Candidate& c : candidatesFor(std::nullopt, 0)) {
          std::vector<std::optional<DensityModel>> fm = foldModels(c, p, opt.fit);
          CandidateScore cs{c.kind, c.components, crossValidatedLogLikelihood(fm, p)};
          if (cs.heldOutLogLikelihood > bestLl) bestLl = cs.heldOutLogLikelihood, best = c, bestFolds = std::move(fm);
          rep.candidates.push_back(cs);
        }
        rep.choice = "held-out likelihood";
      }
      model[k] = fitKind(best, p.all, opt.fit);
      rep.kind = best.kind;
      rep.components = model[k]->components();
      if (k > 0 && bounded) {
        level[k] = boundLevel(*model[k], p.all, bound, outsideShare);
        rep.boundWidening = heldOutWidening(bestFolds, p, bound, outsideShare);
        level[k] -= rep.boundWidening;
      }
    } else {
      rep.choice = "too few pixels (needs " + std::to_string(minSamples(ModelKind::kIndependent)) + ")";
    }
    if (k > 0) {
      const Label label = r.set.add(in.colors[k - 1], in.display[k - 1]);
      ColorModel& cm = r.set.at(label);
      if (model[k]) {
        std::array<double, 3> var = model[k]->variance();
        cm.stats = GaussStats::fromMoments(prep[k].all.total, model[k]->mean(), var);
      } else {
        cm.enabled = false;
      }
    }
    r.colors.push_back(rep);
  }
  // The negative class is reported last (after the colors, in label order).
  if (!r.colors.empty()) std::rotate(r.colors.begin(), r.colors.begin() + 1, r.colors.end());
  if (!used[0] && prep[0].all.total == 0) r.colors.pop_back();
  const auto t1 = std::chrono::steady_clock::now();

  // Independent Gaussians with equal priors and no negative class are the
  // paper's model exactly: use its fast rebuild (<= 1 ms), whose table is what
  // every reader rebuilds from the stored statistics.
  bool paperModel = !model[0];
  for (size_t k = 1; k <= n; ++k)
    if (model[k])
      paperModel = paperModel && model[k]->kind() == ModelKind::kIndependent && prior[k] == prior[active0(model)];
  if (paperModel) {
    buildColorMap(r.set, r.map);
    r.models.assign(model.begin() + 1, model.end());
    r.fitMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
    r.mapMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    return r;
  }

  std::vector<DensityMapClass> classes;
  for (size_t k = 0; k <= n; ++k)
    if (model[k]) classes.push_back({&*model[k], std::log(prior[k]), level[k], static_cast<Label>(k)});
  buildDensityMap(classes, r.map);
  r.models.assign(model.begin() + 1, model.end());
  r.fitMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
  r.mapMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  return r;
}

}  // namespace cp::color
