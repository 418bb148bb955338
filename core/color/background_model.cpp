#include "chromaplan/color/background_model.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace cp::color {

BackgroundModel::BackgroundModel() : counts_(static_cast<size_t>(kBins) * kBins * kBins, 0) {}

void BackgroundModel::add(const cv::Mat& ycbcr, const cv::Mat& mask, int stride) {
  CV_Assert(ycbcr.type() == CV_8UC3 && mask.type() == CV_8UC1 && ycbcr.size() == mask.size());
  const int step = std::max(1, stride);
  for (int y = 0; y < ycbcr.rows; y += step) {
    const uint8_t* m = mask.ptr<uint8_t>(y);
    const uint8_t* p = ycbcr.ptr<uint8_t>(y);
    for (int x = 0; x < ycbcr.cols; x += step) {
      if (!m[x]) continue;
      ++counts_[index(p[3 * x] >> kShift, p[3 * x + 1] >> kShift, p[3 * x + 2] >> kShift)];
      ++total_;
    }
  }
}

void BackgroundModel::clear() {
  std::fill(counts_.begin(), counts_.end(), 0);
  total_ = 0;
}

double BackgroundModel::density(int by, int bcb, int bcr) const {
  if (total_ == 0) return 0;
  constexpr double kBinVolume = double(1 << kShift) * (1 << kShift) * (1 << kShift);
  return counts_[index(by, bcb, bcr)] / (static_cast<double>(total_) * kBinVolume);
}

int64_t clearBackgroundCells(const ColorModelSet& set, const BackgroundModel& bg, const BackgroundOptions& opt,
                             ColorMap& map) {
  if (bg.pixels() < opt.minPixels || opt.prior <= 0) return 0;
  // Per label: the Gaussian's constants, so a cell costs one distance.
  std::vector<std::optional<Mahalanobis2>> d2(set.size() + 1), core(set.size() + 1);  // by label; empty: not in the map
  std::vector<double> logNorm(set.size() + 1, 0);
  ColorModelSet seen = set;  // the single-view Gaussians
  seen.params.intensitySpread = 0;
  for (size_t k = 1; k <= set.size(); ++k) {
    const Label label = static_cast<Label>(k);
    if (!set.inMap(label)) continue;
    d2[k].emplace(set, label);
    core[k].emplace(seen, label);
    logNorm[k] = d2[k]->logNorm();
  }
  const double protect2 = opt.protectBound > 0 ? opt.protectBound * opt.protectBound : -1;
  int64_t cleared = 0;
  constexpr int n = BackgroundModel::kCellsPerBin;
  for (int by = 0; by < BackgroundModel::kBins; ++by)
    for (int bcb = 0; bcb < BackgroundModel::kBins; ++bcb)
      for (int bcr = 0; bcr < BackgroundModel::kBins; ++bcr) {
        const double f = opt.prior * bg.density(by, bcb, bcr);
        if (!(f > 0)) continue;
        const double logF = std::log(f);
        for (int iy = by * n; iy < (by + 1) * n; ++iy)
          for (int icb = bcb * n; icb < (bcb + 1) * n; ++icb)
            for (int icr = bcr * n; icr < (bcr + 1) * n; ++icr) {
              // Read through the const table and write through row(): a non-zero cell's row
              // was written by the build already, so the next clear() stays a partial one.
              const Label cell = std::as_const(map).cell(iy, icb, icr);
              if (cell == 0 || cell > set.size() || !d2[cell]) continue;
              const double y = ColorMap::cellCentre(iy), cb = ColorMap::cellCentre(icb), cr = ColorMap::cellCentre(icr);
              if (logF <= logNorm[cell] - 0.5 * (*d2[cell])(y, cb, cr)) continue;
              if ((*core[cell])(y, cb, cr) > protect2) {
                map.row(iy, icb)[icr] = 0;
                ++cleared;
              }
            }
      }
  return cleared;
}

}  // namespace cp::color
