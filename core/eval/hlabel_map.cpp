#include "chromaplan/eval/hlabel_map.hpp"

#include <algorithm>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace cp {

namespace {

constexpr int kSide = 64;
constexpr size_t kCells = size_t{kSide} * kSide * kSide;

size_t cell64(int y, int cb, int cr) {
  return (static_cast<size_t>(y) << 12) | (static_cast<size_t>(cb) << 6) | static_cast<size_t>(cr);
}

}  // namespace

void buildHLabelMap(const World& world, const std::vector<DriveFrame>& training, color::ColorMap& out,
                    const HLabelOptions& opt) {
  // Labels a frame can carry: 0 and palette k + 1. Non-schedule colors vote as 0.
  const int nLabels = static_cast<int>(world.colors.size()) + 1;
  std::vector<uint8_t> voteAs(nLabels, 0);
  for (const auto& name : world.schedule.colors) {
    const int c = world.colorIndex(name);
    voteAs[c + 1] = static_cast<uint8_t>(c + 1);
  }
  std::vector<uint32_t> votes(kCells * nLabels, 0);
  const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3));
  cv::Mat core;
  for (const auto& f : training) {
    for (int l = 0; l < nLabels; ++l) {
      cv::erode(f.labels == l, core, k3);
      core &= f.roi;
      const uint8_t vote = voteAs[l];
      for (int y = 0; y < core.rows; ++y) {
        const uint8_t* m = core.ptr<uint8_t>(y);
        const cv::Vec3b* px = f.image.ptr<cv::Vec3b>(y);
        for (int x = 0; x < core.cols; ++x)
          if (m[x]) ++votes[cell64(px[x][0] >> 2, px[x][1] >> 2, px[x][2] >> 2) * nLabels + vote];
      }
    }
  }
  // Majority per voted cell.
  std::vector<uint8_t> label(kCells, 0);
  std::vector<uint32_t> total(kCells, 0);
  for (size_t i = 0; i < kCells; ++i) {
    const uint32_t* v = &votes[i * nLabels];
    int best = 0;
    for (int l = 0; l < nLabels; ++l) {
      total[i] += v[l];
      if (v[l] > v[best]) best = l;
    }
    label[i] = static_cast<uint8_t>(best);
  }
  // Nearest fill: every voted cell offers its label to the empty cells around it.
  const int r = opt.fillRadius;
  std::vector<uint8_t> filled = label;
  std::vector<int> bestD2(kCells, r * r + 1);
  std::vector<uint32_t> bestVotes(kCells, 0);
  for (int y = 0; y < kSide; ++y)
    for (int cb = 0; cb < kSide; ++cb)
      for (int cr = 0; cr < kSide; ++cr) {
        const size_t src = cell64(y, cb, cr);
        if (!total[src]) continue;
        for (int dy = -r; dy <= r; ++dy)
          for (int db = -r; db <= r; ++db)
            for (int dr = -r; dr <= r; ++dr) {
              const int d2 = dy * dy + db * db + dr * dr, ty = y + dy, tb = cb + db, tr = cr + dr;
              if (d2 > r * r || ty < 0 || tb < 0 || tr < 0 || ty >= kSide || tb >= kSide || tr >= kSide) continue;
              const size_t dst = cell64(ty, tb, tr);
              if (total[dst]) continue;
              const bool better = d2 < bestD2[dst] ||
                                  (d2 == bestD2[dst] && (total[src] > bestVotes[dst] ||
                                                         (total[src] == bestVotes[dst] && label[src] < filled[dst])));
              if (!better) continue;
              bestD2[dst] = d2;
              bestVotes[dst] = total[src];
              filled[dst] = label[src];
            }
      }
  for (int iy = 0; iy < color::ColorMap::kSide; ++iy)
    for (int ib = 0; ib < color::ColorMap::kSide; ++ib)
      for (int ir = 0; ir < color::ColorMap::kSide; ++ir)
        out.cell(iy, ib, ir) = filled[cell64(iy >> 1, ib >> 1, ir >> 1)];
}

}  // namespace cp
