#include "chromaplan/eval/photo_peers.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <opencv2/ml.hpp>
#include <stdexcept>

namespace cp {

namespace {

using color::ColorMap;
using color::Label;

struct ClassMoments {
  int64_t n = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  // population covariance
};

std::vector<ClassMoments> moments(const LabelledSamples& s) {
  if (s.classes < 1 || s.size() == 0) throw std::invalid_argument("photo peers: no samples");
  std::vector<ClassMoments> m(s.classes + 1);
  for (size_t i = 0; i < s.size(); ++i) {
    ClassMoments& c = m[s.label[i]];
    ++c.n;
    c.mean += Eigen::Vector3d(s.ycbcr[3 * i], s.ycbcr[3 * i + 1], s.ycbcr[3 * i + 2]);
  }
  for (auto& c : m)
    if (c.n) c.mean /= static_cast<double>(c.n);
  for (size_t i = 0; i < s.size(); ++i) {
    ClassMoments& c = m[s.label[i]];
    const Eigen::Vector3d d = Eigen::Vector3d(s.ycbcr[3 * i], s.ycbcr[3 * i + 1], s.ycbcr[3 * i + 2]) - c.mean;
    c.cov += d * d.transpose();
  }
  for (auto& c : m)
    if (c.n) c.cov /= static_cast<double>(c.n);
  return m;
}

// Fills every cell with the argmax over classes of score(k, centre).
template <typename Score>
void fillByArgmax(int classes, ColorMap& map, Score score) {
  for (int iy = 0; iy < ColorMap::kSide; ++iy)
    for (int icb = 0; icb < ColorMap::kSide; ++icb)
      for (int icr = 0; icr < ColorMap::kSide; ++icr) {
        const Eigen::Vector3d c(ColorMap::cellCentre(iy), ColorMap::cellCentre(icb), ColorMap::cellCentre(icr));
        double best = -std::numeric_limits<double>::infinity();
        Label bestK = 0;
        for (int k = 1; k <= classes; ++k) {
          const double v = score(k, c);
          if (v > best) best = v, bestK = static_cast<Label>(k);
        }
        map.cell(iy, icb, icr) = bestK;
      }
}

}  // namespace

void buildNaiveBayesMap(const LabelledSamples& s, ColorMap& map) {
  const auto m = moments(s);
  // scikit-learn's var_smoothing: 1e-9 of the largest variance, so no class has a zero variance.
  double maxVar = 0;
  for (const auto& c : m) maxVar = std::max(maxVar, c.cov.diagonal().maxCoeff());
  const double eps = 1e-9 * maxVar;
  std::vector<double> logPrior(s.classes + 1, -std::numeric_limits<double>::infinity());
  for (int k = 1; k <= s.classes; ++k)
    if (m[k].n) logPrior[k] = std::log(static_cast<double>(m[k].n) / static_cast<double>(s.size()));
  fillByArgmax(s.classes, map, [&](int k, const Eigen::Vector3d& x) {
    if (!m[k].n) return -std::numeric_limits<double>::infinity();
    double v = logPrior[k];
    for (int ch = 0; ch < 3; ++ch) {
      const double var = m[k].cov(ch, ch) + eps, d = x[ch] - m[k].mean[ch];
      v -= 0.5 * (std::log(var) + d * d / var);
    }
    return v;
  });
}

void buildQdaMap(const LabelledSamples& s, ColorMap& map) {
  const auto m = moments(s);
  std::vector<Eigen::Matrix3d> inv(s.classes + 1);
  std::vector<double> offset(s.classes + 1, -std::numeric_limits<double>::infinity());
  for (int k = 1; k <= s.classes; ++k) {
    if (!m[k].n) continue;
    // A tiny ridge keeps a class with a degenerate channel (a flat synthetic color) invertible.
    const Eigen::Matrix3d cov = m[k].cov + 1e-6 * Eigen::Matrix3d::Identity();
    inv[k] = cov.inverse();
    offset[k] =
        std::log(static_cast<double>(m[k].n) / static_cast<double>(s.size())) - 0.5 * std::log(cov.determinant());
  }
  fillByArgmax(s.classes, map, [&](int k, const Eigen::Vector3d& x) {
    if (!m[k].n) return -std::numeric_limits<double>::infinity();
    const Eigen::Vector3d d = x - m[k].mean;
    return offset[k] - 0.5 * d.dot(inv[k] * d);
  });
}

void buildOpenCvNormalBayesMap(const LabelledSamples& s, ColorMap& map) {
  if (s.size() == 0) throw std::invalid_argument("photo peers: no samples");
  cv::Mat samples(static_cast<int>(s.size()), 3, CV_32F), responses(static_cast<int>(s.size()), 1, CV_32S);
  for (size_t i = 0; i < s.size(); ++i) {
    for (int ch = 0; ch < 3; ++ch) samples.at<float>(static_cast<int>(i), ch) = s.ycbcr[3 * i + ch];
    responses.at<int>(static_cast<int>(i)) = s.label[i];
  }
  auto nb = cv::ml::NormalBayesClassifier::create();
  nb->train(samples, cv::ml::ROW_SAMPLE, responses);
  cv::Mat centres(static_cast<int>(ColorMap::kCells), 3, CV_32F);
  for (int iy = 0; iy < ColorMap::kSide; ++iy)
    for (int icb = 0; icb < ColorMap::kSide; ++icb)
      for (int icr = 0; icr < ColorMap::kSide; ++icr) {
        float* row = centres.ptr<float>(static_cast<int>(ColorMap::cellIndex(iy, icb, icr)));
        row[0] = static_cast<float>(ColorMap::cellCentre(iy));
        row[1] = static_cast<float>(ColorMap::cellCentre(icb));
        row[2] = static_cast<float>(ColorMap::cellCentre(icr));
      }
  cv::Mat out;
  nb->predict(centres, out);
  cv::Mat labels;
  out.convertTo(labels, CV_32S);
  for (size_t i = 0; i < ColorMap::kCells; ++i) map.data()[i] = static_cast<Label>(labels.at<int>(static_cast<int>(i)));
}

void buildHistogramMap(const LabelledSamples& s, ColorMap& map) {
  constexpr int kBins = 64, kShift = 2;  // 4 code values a bin: 2x2x2 map cells
  const int k1 = s.classes + 1;
  auto at = [&](int y, int cb, int cr) { return ((static_cast<size_t>(y) * kBins + cb) * kBins + cr) * k1; };
  std::vector<uint32_t> counts(static_cast<size_t>(kBins) * kBins * kBins * k1, 0);
  for (size_t i = 0; i < s.size(); ++i)
    ++counts[at(s.ycbcr[3 * i] >> kShift, s.ycbcr[3 * i + 1] >> kShift, s.ycbcr[3 * i + 2] >> kShift) + s.label[i]];
  std::vector<uint64_t> sum(k1);
  for (int y = 0; y < kBins; ++y)
    for (int cb = 0; cb < kBins; ++cb)
      for (int cr = 0; cr < kBins; ++cr) {
        std::fill(sum.begin(), sum.end(), 0);
        for (int dy = -1; dy <= 1; ++dy)
          for (int dcb = -1; dcb <= 1; ++dcb)
            for (int dcr = -1; dcr <= 1; ++dcr) {
              const int ny = y + dy, ncb = cb + dcb, ncr = cr + dcr;
              if (ny < 0 || ncb < 0 || ncr < 0 || ny >= kBins || ncb >= kBins || ncr >= kBins) continue;
              const size_t base = at(ny, ncb, ncr);
              for (int k = 1; k < k1; ++k) sum[k] += counts[base + k];
            }
        Label best = 0;
        uint64_t bestCount = 0;
        for (int k = 1; k < k1; ++k)
          if (sum[k] > bestCount) bestCount = sum[k], best = static_cast<Label>(k);
        for (int i = 0; i < 8; ++i) map.cell(2 * y + (i >> 2), 2 * cb + ((i >> 1) & 1), 2 * cr + (i & 1)) = best;
      }
}

}  // namespace cp
