// The context check before a region is learnt (beyond the paper). The target
// search matches a region's size and shape, not its color, so at a confidently
// wrong estimate it can find a same-sized patch of the room beside a beacon and
// learn the room's grey as the beacon's color; Valid() then passes on the same
// patch. The colors already learnt around the target say whether the candidate
// is the target: the world model puts them next to it, so, moved by the
// candidate's offset from its projection, they must show their own colors.
#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/plan/planner.hpp"

namespace cp {

Planner::ContextAgreement Planner::contextAgreement(const Tick& t) const {
  ContextAgreement a;
  if (!state_.candidate.found || state_.targetRegion < 0) return a;
  std::vector<bool> known(world_.colors.size(), false);
  for (const auto& p : progress_)
    known[p.colorIndex] =
        p.colorIndex != state_.colorIndex && p.learnt && p.valid && models_.inMap(labelOf(p.colorIndex));
  if (std::none_of(known.begin(), known.end(), [](bool k) { return k; })) return a;
  const ModelProjection mp = projectModel(world_, estimatedCamera(t.frame.head), /*includeClutter=*/true);
  const cv::Mat target = targetMask(mp);
  const cv::Rect expected = cv::boundingRect(target);
  if (expected.area() == 0) return a;
  const cv::Rect& found = state_.candidate.box;
  const cv::Point shift(found.x + found.width / 2 - (expected.x + expected.width / 2),
                        found.y + found.height / 2 - (expected.y + expected.height / 2));
  // A ring around the target, half the region's smaller side wide (at least 6 px):
  // a beacon's other bands and post, the carpet under a goal or a wall, the wall
  // behind. Farther pixels would let a large region (the carpet) agree whatever
  // the candidate is.
  const int ring = std::max(6, std::min(expected.width, expected.height) / 2);
  const cv::Rect image(0, 0, mp.regionIds.cols, mp.regionIds.rows);
  cv::Mat around;
  cv::dilate(target, around, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * ring + 1, 2 * ring + 1)));
  around.setTo(0, target);
  // 2 px off every region's edge: blur, jitter and a residual rotation mix colors there.
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5));
  for (int c = 0; c < static_cast<int>(known.size()); ++c) {
    if (!known[c]) continue;
    cv::Mat m(mp.regionIds.size(), CV_8UC1, cv::Scalar(0));
    for (size_t i = 0; i < mp.regions.size(); ++i)
      if (mp.regions[i].colorIndex == c && world_.objects[mp.regions[i].objectIndex].labelled())
        m.setTo(255, mp.maskOfRegion(static_cast<int>(i)));
    cv::erode(m, m, kernel, cv::Point(-1, -1), 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    const color::Label label = labelOf(c);
    m &= around;
    for (int y = 0; y < image.height; ++y) {
      const int sy = y + shift.y;
      if (sy < 0 || sy >= image.height) continue;
      const uint8_t* row = m.ptr<uint8_t>(y);
      const uint8_t* p = t.frame.image.ptr<uint8_t>(sy);
      for (int x = 0; x < image.width; ++x) {
        const int sx = x + shift.x;
        if (!row[x] || sx < 0 || sx >= image.width) continue;
        ++a.pixels;
        a.agreeing += map_.lookup(p[3 * sx], p[3 * sx + 1], p[3 * sx + 2]) == label;
      }
    }
  }
  return a;
}

}  // namespace cp
