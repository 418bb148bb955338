#include "chromaplan/color/density_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/math.hpp"

namespace cp::color {

namespace {

constexpr int kHistSide = 64;          // bins per axis, 4 code values each
constexpr double kHistBinVolume = 64;  // code values^3 per bin
constexpr double kHistShare = 0.98;    // the rest is the full Gaussian (no zero density)
const double kLog2Pi = std::log(2.0 * kPi);

struct Moments {
  double weight = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

Eigen::Vector3d point(const std::array<uint8_t, 3>& v) {
  return {double(v[0]), double(v[1]), double(v[2])};
}

// Weighted moments of the samples with per-value weights w (counts times responsibilities).
Moments moments(const WeightedSamples& s, const std::vector<double>& w) {
  Moments m;
  for (size_t i = 0; i < s.value.size(); ++i) {
    m.weight += w[i];
    m.mean += w[i] * point(s.value[i]);
  }
  if (!(m.weight > 0)) return m;
  m.mean /= m.weight;
  for (size_t i = 0; i < s.value.size(); ++i) {
    const Eigen::Vector3d d = point(s.value[i]) - m.mean;
    m.cov += w[i] * d * d.transpose();
  }
  m.cov /= m.weight;
  return m;
}

// Raises every eigenvalue to the floor: the covariance stays positive definite
// and no direction is narrower than the variance floor.
Eigen::Matrix3d floorCovariance(const Eigen::Matrix3d& cov, double floor) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Vector3d ev = es.eigenvalues().cwiseMax(floor);
  return es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
}

double logSumExp(double a, double b) {
  if (a < b) std::swap(a, b);
  if (a == -std::numeric_limits<double>::infinity()) return a;
  return a + std::log1p(std::exp(b - a));
}

std::vector<double> countWeights(const WeightedSamples& s) {
  return {s.count.begin(), s.count.end()};
}

}  // namespace

std::string modelKindName(ModelKind k) {
  switch (k) {
    case ModelKind::kIndependent:
      return "independent";
    case ModelKind::kFull:
      return "full";
    case ModelKind::kMixture:
      return "mixture";
    case ModelKind::kHistogram:
      return "histogram";
  }
  return "?";
}

ModelKind parseModelKind(const std::string& name) {
  for (ModelKind k : {ModelKind::kIndependent, ModelKind::kFull, ModelKind::kMixture, ModelKind::kHistogram})
    if (modelKindName(k) == name) return k;
  throw InputError("unknown color model '" + name + "' (expected independent, full, mixture or histogram)");
}

int64_t minSamples(ModelKind k, int mixtureComponents) {
  switch (k) {
    case ModelKind::kIndependent:
    case ModelKind::kFull:
      return 30;
    case ModelKind::kMixture:
      return 200 * int64_t{mixtureComponents};
    case ModelKind::kHistogram:
      return 5000;
  }
  return 0;
}

double DensityModel::gaussLog(const Gauss& g, double y, double cb, double cr) const {
  const double d[3] = {y - g.mean[0], cb - g.mean[1], cr - g.mean[2]};
  const auto& p = g.prec;
  const double q = p[0] * d[0] * d[0] + p[4] * d[1] * d[1] + p[8] * d[2] * d[2] +
                   2 * (p[1] * d[0] * d[1] + p[2] * d[0] * d[2] + p[5] * d[1] * d[2]);
  return g.logWeightNorm - 0.5 * q;
}

double DensityModel::logDensity(double y, double cb, double cr) const {
  double l = -std::numeric_limits<double>::infinity();
  for (const Gauss& g : gauss_) l = logSumExp(l, gaussLog(g, y, cb, cr));
  if (kind_ != ModelKind::kHistogram) return l;
  auto bin = [](double v) { return std::clamp(static_cast<int>(v) >> 2, 0, kHistSide - 1); };
  const double h = histLog_[(bin(y) * kHistSide + bin(cb)) * kHistSide + bin(cr)];
  return logSumExp(histWeightLog_ + h, std::log1p(-kHistShare) + l);
}

double DensityModel::meanLogLikelihood(const WeightedSamples& s) const {
  if (s.empty()) return 0;
  double sum = 0;
  for (size_t i = 0; i < s.value.size(); ++i)
    sum += s.count[i] * logDensity(s.value[i][0], s.value[i][1], s.value[i][2]);
  return sum / static_cast<double>(s.total);
}

DensityModel DensityModel::fit(ModelKind k, const WeightedSamples& s, const FitOptions& opt) {
  const int comps = std::clamp(opt.mixtureComponents, 2, 4);
  const int64_t need = minSamples(k, comps);
  if (static_cast<int64_t>(s.total) < need)
    throw InputError("a " + modelKindName(k) + " model needs at least " + std::to_string(need) + " pixels, got " +
                     std::to_string(s.total));
  DensityModel m;
  m.kind_ = k;
  const Moments all = moments(s, countWeights(s));
  for (int c = 0; c < 3; ++c) {
    m.mean_[c] = all.mean[c];
    m.var_[c] = all.cov(c, c);
  }
  auto addGauss = [&m](double weight, const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov) {
    Gauss g;
    const Eigen::Matrix3d prec = cov.inverse();
    g.logWeightNorm = std::log(weight) - 1.5 * kLog2Pi - 0.5 * std::log(cov.determinant());
    for (int i = 0; i < 3; ++i) g.mean[i] = mean[i];
    for (int i = 0; i < 9; ++i) g.prec[i] = prec(i / 3, i % 3);
    m.gauss_.push_back(g);
  };

  if (k == ModelKind::kIndependent) {
    Eigen::Matrix3d diag = Eigen::Matrix3d::Zero();
    for (int c = 0; c < 3; ++c) diag(c, c) = std::max(all.cov(c, c), opt.varianceFloor);
    addGauss(1.0, all.mean, diag);
    return m;
  }
  const Eigen::Matrix3d fullCov = floorCovariance(all.cov, opt.varianceFloor);
  if (k == ModelKind::kFull) {
    addGauss(1.0, all.mean, fullCov);
    return m;
  }
  if (k == ModelKind::kHistogram) {
    addGauss(1.0, all.mean, fullCov);  // the 2% share that keeps every density above zero
    std::vector<double> h(size_t{kHistSide} * kHistSide * kHistSide, 0.0);
    for (size_t i = 0; i < s.value.size(); ++i)
      h[((s.value[i][0] >> 2) * kHistSide + (s.value[i][1] >> 2)) * kHistSide + (s.value[i][2] >> 2)] += s.count[i];
    // Binomial [1 4 6 4 1]/16 along each axis (a Gaussian of one bin's sigma):
    // neighbouring code values of a surface under slightly other light are as
    // likely as the ones seen. Mass pushed off the cube is renormalised below.
    const double kernel[5] = {1 / 16.0, 4 / 16.0, 6 / 16.0, 4 / 16.0, 1 / 16.0};
    std::vector<double> tmp(h.size());
    const size_t stride[3] = {size_t{kHistSide} * kHistSide, size_t{kHistSide}, 1};
    for (int axis = 0; axis < 3; ++axis) {
      std::fill(tmp.begin(), tmp.end(), 0.0);
      for (size_t i = 0; i < h.size(); ++i) {
        if (h[i] == 0) continue;
        const int pos = static_cast<int>(i / stride[axis] % kHistSide);
        for (int t = -2; t <= 2; ++t)
          if (pos + t >= 0 && pos + t < kHistSide)
            tmp[i + t * static_cast<std::ptrdiff_t>(stride[axis])] += kernel[t + 2] * h[i];
      }
      h.swap(tmp);
    }
    const double sum = std::accumulate(h.begin(), h.end(), 0.0);
    m.histLog_.resize(h.size());
    for (size_t i = 0; i < h.size(); ++i) m.histLog_[i] = static_cast<float>(std::log(h[i] / (sum * kHistBinVolume)));
    m.histWeightLog_ = std::log(kHistShare);
    return m;
  }

  // kMixture: EM from a deterministic start. The values are ordered along the
  // principal axis and cut into `comps` slices of equal pixel mass; each slice's
  // moments start one component. No random restarts, so no seed is needed.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(fullCov);
  const Eigen::Vector3d axis = es.eigenvectors().col(2);
  std::vector<size_t> order(s.value.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> proj(s.value.size());
  for (size_t i = 0; i < s.value.size(); ++i) proj[i] = axis.dot(point(s.value[i]));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return proj[a] < proj[b]; });
  std::vector<std::vector<double>> resp(comps, std::vector<double>(s.value.size(), 0.0));
  double cum = 0;
  for (size_t i : order) {
    const int slice = std::min(comps - 1, static_cast<int>(cum * comps / static_cast<double>(s.total)));
    resp[slice][i] = s.count[i];
    cum += s.count[i];
  }
  double lastLl = -std::numeric_limits<double>::infinity();
  for (int iter = 0; iter <= opt.emIterations; ++iter) {
    m.gauss_.clear();
    for (const std::vector<double>& r : resp) {
      const Moments mc = moments(s, r);
      // A component that lost (almost) all of its pixels is dropped, not kept as a spike.
      if (mc.weight < 10) continue;
      addGauss(mc.weight / static_cast<double>(s.total), mc.mean, floorCovariance(mc.cov, opt.varianceFloor));
    }
    if (iter == opt.emIterations) break;
    resp.assign(m.gauss_.size(), std::vector<double>(s.value.size(), 0.0));
    double ll = 0;
    std::vector<double> lg(m.gauss_.size());
    for (size_t i = 0; i < s.value.size(); ++i) {
      double tot = -std::numeric_limits<double>::infinity();
      for (size_t c = 0; c < m.gauss_.size(); ++c) {
        lg[c] = m.gaussLog(m.gauss_[c], s.value[i][0], s.value[i][1], s.value[i][2]);
        tot = logSumExp(tot, lg[c]);
      }
      ll += s.count[i] * tot;
      for (size_t c = 0; c < m.gauss_.size(); ++c) resp[c][i] = s.count[i] * std::exp(lg[c] - tot);
    }
    ll /= static_cast<double>(s.total);
    if (ll - lastLl < 1e-6) break;
    lastLl = ll;
  }
  return m;
}

}  // namespace cp::color
