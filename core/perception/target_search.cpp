#include "chromaplan/perception/target_search.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "chromaplan/color/regions.hpp"

namespace cp {

double scoreCandidate(const cv::Rect& box, int area, const cv::Rect& eb, int expectedArea, double searchRadius) {
  if (box.area() <= 0 || eb.area() <= 0 || area <= 0 || expectedArea <= 0) return 0;
  auto agree = [](double a, double b) { return std::min(a, b) / std::max(a, b); };
  const double sw = agree(box.width, eb.width), sh = agree(box.height, eb.height);
  const double fill = agree(static_cast<double>(area) / box.area(), static_cast<double>(expectedArea) / eb.area());
  const double dx = (box.x + box.width / 2.0) - (eb.x + eb.width / 2.0);
  const double dy = (box.y + box.height / 2.0) - (eb.y + eb.height / 2.0);
  const double shift = std::exp(-(dx * dx + dy * dy) / (2 * searchRadius * searchRadius));
  // Square roots soften the product so one moderately off factor does not veto a good match.
  return std::sqrt(sw * sh) * std::sqrt(fill) * shift;
}

namespace {

// The value floodFill paints the chosen part with (any value a binary mask does not hold).
constexpr int kPartValue = 128;

// Index of the one part larger than every other of a mask whose parts all hold one value
// (then findRegions' parts are the mask's 8-connected components); -1 on a tie for the
// largest or a mask of several values.
int largestPart(const std::vector<color::Region>& parts) {
  int best = 0;
  bool tie = false;
  for (size_t k = 1; k < parts.size(); ++k) {
    if (parts[k].label != parts[0].label) return -1;
    if (parts[k].area > parts[best].area) {
      best = static_cast<int>(k);
      tie = false;
    } else if (parts[k].area == parts[best].area) {
      tie = true;
    }
  }
  return tie || parts[0].label == kPartValue ? -1 : best;
}

}  // namespace

CandidateRegion findTargetRegion(const cv::Mat& ycbcr, const cv::Mat& knownLabels, const cv::Mat& expectedMask,
                                 const TargetSearchOptions& opt) {
  CandidateRegion out;
  out.expectedArea = cv::countNonZero(expectedMask);
  if (out.expectedArea < opt.minArea) {
    out.reason = "expected region too small or out of view (" + std::to_string(out.expectedArea) + " px)";
    return out;
  }
  // An occluder can split the expected region (a goal in front of a wall): match
  // against its largest visible part, which is what one homogeneous fill can find.
  cv::Mat expectedPart = expectedMask;
  // Usually the expected region is one piece: the run-length count is much cheaper
  // than connected-component labelling (and single-threaded). When it is not, the one
  // largest part is filled from its first pixel; OpenCV's labelling (multi-threaded, a
  // few percent of a learning run) only breaks ties, which need its label order.
  const std::vector<color::Region> parts = color::findRegions(expectedMask);
  const int largest = parts.size() > 1 ? largestPart(parts) : -1;
  if (largest >= 0) {
    const color::Region& p = parts[largest];
    cv::Mat filled = expectedMask.clone();
    cv::floodFill(filled, cv::Point(p.firstX, p.y), kPartValue, nullptr, 0, 0, 8);
    expectedPart = filled == kPartValue;
    out.expectedArea = static_cast<int>(p.area);
  } else if (parts.size() > 1) {
    cv::Mat cc, stats, centroids;
    const int n = cv::connectedComponentsWithStats(expectedMask, cc, stats, centroids, 8, CV_32S);
    int best = 1;
    for (int k = 2; k < n; ++k)
      if (stats.at<int>(k, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = k;
    expectedPart = cc == best;
    out.expectedArea = stats.at<int>(best, cv::CC_STAT_AREA);
  }
  out.expectedBox = cv::boundingRect(expectedPart);

  // Light smoothing: sensor noise would otherwise break the floating-range fill.
  cv::Mat smooth;
  cv::GaussianBlur(ycbcr, smooth, cv::Size(3, 3), 0.8);

  // Fill mask (2 px larger, as floodFill wants): 1 = blocked (a known color), k >= 2 = component k.
  cv::Mat fill(ycbcr.rows + 2, ycbcr.cols + 2, CV_8UC1, cv::Scalar(0));
  cv::Mat inner = fill(cv::Rect(1, 1, ycbcr.cols, ycbcr.rows));
  inner.setTo(1, knownLabels != 0);

  // Seeds: a grid inside the eroded expected mask first, then around it.
  cv::Mat core;
  cv::erode(expectedPart, core, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  if (cv::countNonZero(core) == 0) core = expectedPart;
  std::vector<cv::Point> seeds;
  const cv::Rect& eb = out.expectedBox;
  for (int y = eb.y + opt.seedStep / 2; y < eb.y + eb.height; y += opt.seedStep)
    for (int x = eb.x + opt.seedStep / 2; x < eb.x + eb.width; x += opt.seedStep)
      if (core.at<uint8_t>(y, x)) seeds.emplace_back(x, y);
  if (seeds.empty()) seeds.emplace_back(eb.x + eb.width / 2, eb.y + eb.height / 2);
  // Thin regions or too many seeds: keep an even subset.
  if (static_cast<int>(seeds.size()) > opt.maxSeeds) {
    std::vector<cv::Point> sub;
    sub.reserve(opt.maxSeeds);
    for (int k = 0; k < opt.maxSeeds; ++k) sub.push_back(seeds[k * seeds.size() / opt.maxSeeds]);
    seeds.swap(sub);
  }
  const int r = static_cast<int>(opt.searchRadius);
  const cv::Point c(eb.x + eb.width / 2, eb.y + eb.height / 2);
  for (int dy = -r; dy <= r; dy += r)
    for (int dx = -r; dx <= r; dx += r)
      if (dx || dy) seeds.emplace_back(c.x + dx, c.y + dy);
  // A heading error shifts the region sideways: seed the expected row densely out to
  // the search radius, so a narrow region (a beacon band) offset by less than the
  // radius is not stepped over.
  const int rowStep = std::max(opt.seedStep, eb.width / 2);
  for (int dx = rowStep; dx < r; dx += rowStep) {
    seeds.emplace_back(c.x + dx, c.y);
    seeds.emplace_back(c.x - dx, c.y);
  }

  const cv::Scalar diff(opt.lumaDiff, opt.chromaDiff, opt.chromaDiff);
  int nextId = 2, bestId = -1;
  double bestScore = 0;
  cv::Rect bestBox;
  int bestArea = 0;
  for (const auto& s : seeds) {
    if (s.x < 0 || s.y < 0 || s.x >= ycbcr.cols || s.y >= ycbcr.rows) continue;
    if (inner.at<uint8_t>(s)) continue;  // known color or already in a component
    if (nextId > 254) break;
    cv::Rect box;
    const int flags = 4 | cv::FLOODFILL_MASK_ONLY | (nextId << 8);
    const int area = cv::floodFill(smooth, fill, s, cv::Scalar(), &box, diff, diff, flags);
    double sc = scoreCandidate(box, area, eb, out.expectedArea, opt.searchRadius);
    // Containment: a candidate reaching far outside the expected box (plus the
    // search margin) is some other surface, however well its size matches.
    const cv::Rect window(eb.x - r, eb.y - r, eb.width + 2 * r, eb.height + 2 * r);
    const double inside = static_cast<double>((box & window).area()) / std::max(1, box.area());
    sc *= inside;
    if (sc > bestScore) {
      bestScore = sc;
      bestId = nextId;
      bestBox = box;
      bestArea = area;
    }
    ++nextId;
  }
  out.score = bestScore;
  out.box = bestBox;
  out.area = bestArea;
  if (bestId < 0 || bestScore < opt.minScore) {
    out.reason = bestId < 0
                     ? "no unknown-colored pixels near the expected region"
                     : "best candidate scores " + std::to_string(bestScore) + " < " + std::to_string(opt.minScore);
    return out;
  }
  cv::Mat comp = inner == bestId;
  // One surface of one color is homogeneous in chroma; a fill that leaked into a
  // neighbouring surface through a soft edge is not. Reject it rather than learn a blend.
  cv::Scalar mean, sd;
  cv::meanStdDev(smooth, mean, sd, comp);
  auto heterogeneous = [&] { return sd[1] > opt.maxChromaSd || sd[2] > opt.maxChromaSd || sd[0] > opt.maxLumaSd; };
  if (heterogeneous()) {
    // The fill may have leaked into a similar neighbour (an orange poster touching
    // a yellow goal): keep only its part near the expected region and look again.
    cv::Mat near;
    cv::dilate(expectedPart, near, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
    cv::Mat clipped = comp & near;
    if (cv::countNonZero(clipped) >= out.expectedArea / 2) {
      cv::meanStdDev(smooth, mean, sd, clipped);
      if (!heterogeneous()) {
        comp = clipped;
        out.area = cv::countNonZero(comp);
        out.box = cv::boundingRect(comp);
      }
    }
  }
  if (heterogeneous()) {
    out.reason = "best candidate is not one homogeneous color (sd Y/Cb/Cr " + std::to_string(sd[0]).substr(0, 4) + "/" +
                 std::to_string(sd[1]).substr(0, 4) + "/" + std::to_string(sd[2]).substr(0, 4) + ")";
    return out;
  }
  // Drop the boundary ring: edge pixels mix the target with its neighbours.
  cv::erode(comp, out.mask, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  if (cv::countNonZero(out.mask) < opt.minArea / 2) out.mask = comp;
  out.found = true;
  return out;
}

}  // namespace cp
