// Region statistics must be identical to cv::connectedComponentsWithStats run
// once per color.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/color/regions.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/synthetic.hpp"

using namespace cp::color;

namespace {

using Key = std::tuple<int, int, int, int, int, int64_t, double, double>;

std::vector<Key> ours(const cv::Mat& labels, int conn) {
  std::vector<Key> out;
  for (const Region& r : findRegions(labels, conn))
    out.emplace_back(r.label, r.y, r.x, r.width, r.height, r.area, r.cx, r.cy);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Key> opencv(const cv::Mat& labels, int conn) {
  std::vector<Key> out;
  double mx;
  cv::minMaxLoc(labels, nullptr, &mx);
  for (int k = 1; k <= static_cast<int>(mx); ++k) {
    cv::Mat mask = labels == k, lab, stats, cent;
    const int n = cv::connectedComponentsWithStats(mask, lab, stats, cent, conn, CV_32S);
    for (int i = 1; i < n; ++i)
      out.emplace_back(k, stats.at<int>(i, cv::CC_STAT_TOP), stats.at<int>(i, cv::CC_STAT_LEFT),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT),
                       stats.at<int>(i, cv::CC_STAT_AREA), cent.at<double>(i, 0), cent.at<double>(i, 1));
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expectSame(const cv::Mat& labels, const std::string& what) {
  for (int conn : {8, 4}) {
    SCOPED_TRACE(what + " connectivity " + std::to_string(conn));
    const auto a = ours(labels, conn), b = opencv(labels, conn);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "region " << i;
  }
}

}  // namespace

TEST(Regions, RandomLabelImagesEqualOpenCv) {
  cv::RNG rng(1);
  for (int trial = 0; trial < 12; ++trial) {
    const int w = rng.uniform(1, 90), h = rng.uniform(1, 70), n = rng.uniform(1, 6);
    cv::Mat noise(h, w, CV_8UC1), labels(h, w, CV_8UC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 100);
    const int density = rng.uniform(20, 90);  // percent non-zero
    for (int i = 0; i < w * h; ++i)
      labels.at<uint8_t>(i) = noise.at<uint8_t>(i) < density ? static_cast<uint8_t>(1 + noise.at<uint8_t>(i) % n) : 0;
    expectSame(labels, "trial " + std::to_string(trial));
  }
}

TEST(Regions, StructuredImagesEqualOpenCv) {
  MapBundle b = bundleFromSet(soccerModelSet());
  expectSame(segment(b.map, syntheticScene(b.set, {320, 240}, 3)), "segmented scene");
  cv::Mat truth;
  syntheticScene(b.set, {160, 120}, 4, &truth);
  expectSame(truth, "truth labels");
  // Diagonal chains, checkerboard and U shapes: the cases 4/8 connectivity and
  // union-find merging get wrong first.
  cv::Mat s(40, 40, CV_8UC1, cv::Scalar(0));
  for (int i = 0; i < 40; ++i) s.at<uint8_t>(i, i) = 1;
  for (int y = 0; y < 10; ++y)
    for (int x = 20; x < 30; ++x) s.at<uint8_t>(y, x) = ((x + y) % 2) ? 2 : 0;
  cv::rectangle(s, cv::Rect(2, 20, 3, 15), cv::Scalar(3), cv::FILLED);
  cv::rectangle(s, cv::Rect(12, 20, 3, 15), cv::Scalar(3), cv::FILLED);
  cv::rectangle(s, cv::Rect(2, 34, 13, 2), cv::Scalar(3), cv::FILLED);
  expectSame(s, "shapes");
}

// Runs of every length from 1 to 24 at every offset, in rows as narrow as one pixel and
// both sides of a multiple of eight (runs are scanned eight labels at a time); each
// region's firstX is a pixel of it in its top row.
TEST(Regions, RunsOfEveryLengthAndOffsetEqualOpenCv) {
  for (int w : {1, 7, 8, 9, 16, 17, 37, 64}) {
    cv::Mat labels(48, w, CV_8UC1);
    for (int y = 0; y < labels.rows; ++y) {
      const int len = y % 24 + 1, shift = y / 2;
      for (int x = 0; x < w; ++x) labels.at<uint8_t>(y, x) = static_cast<uint8_t>((x + shift) / len % 3);
    }
    expectSame(labels, "width " + std::to_string(w));
    for (const Region& r : findRegions(labels)) {
      EXPECT_EQ(labels.at<uint8_t>(r.y, r.firstX), r.label);
      EXPECT_GE(r.firstX, r.x);
    }
  }
}

TEST(Regions, EdgeCasesAndOrder) {
  EXPECT_TRUE(findRegions(cv::Mat(5, 5, CV_8UC1, cv::Scalar(0))).empty());
  auto full = findRegions(cv::Mat(5, 7, CV_8UC1, cv::Scalar(4)));
  ASSERT_EQ(full.size(), 1u);
  EXPECT_EQ(full[0].label, 4);
  EXPECT_EQ(full[0].area, 35);
  EXPECT_DOUBLE_EQ(full[0].cx, 3.0);
  EXPECT_DOUBLE_EQ(full[0].cy, 2.0);
  cv::Mat two(4, 4, CV_8UC1, cv::Scalar(0));
  two.at<uint8_t>(3, 0) = 1;
  two.at<uint8_t>(0, 3) = 2;
  auto r = findRegions(two);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].label, 2);  // raster order of the first pixel
  EXPECT_THROW(findRegions(two, 6), std::invalid_argument);
}
