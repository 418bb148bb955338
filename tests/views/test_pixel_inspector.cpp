// The Camera panel's pixel inspector without a display: what a pixel is, and the
// correction a box of pixels makes (issue 11 item 1).
#include <gtest/gtest.h>

#include <cmath>

#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/synthetic.hpp"
#include "chromaplan/views/run/pixel_inspector.hpp"

namespace cp::views {
namespace {

TEST(PixelInspector, ShowsValuesLabelAndDistances) {
  const color::MapBundle b = color::bundleFromSet(color::soccerModelSet());  // green white orange pink blue
  cv::Mat img(4, 6, CV_8UC3, cv::Scalar(110, 105, 100));                     // green's mean
  img.at<cv::Vec3b>(2, 5) = {215, 128, 128};                                 // white's
  PixelInfo info;
  ASSERT_TRUE(inspectPixel(img, 5, 2, b.map, b.set, info));
  EXPECT_EQ(info.y, 215);
  EXPECT_EQ(info.cb, 128);
  EXPECT_EQ(info.cr, 128);
  EXPECT_EQ(info.label, 2);
  ASSERT_EQ(info.distance.size(), 5u);
  EXPECT_NEAR(info.distance[1], std::sqrt(b.set.mahalanobis2(2, 215, 128, 128)), 1e-12);
  EXPECT_GT(info.distance[0], 3.0);  // far from green
  ASSERT_TRUE(inspectPixel(img, 0, 0, b.map, b.set, info));
  EXPECT_EQ(info.label, 1);
  EXPECT_FALSE(inspectPixel(img, 6, 0, b.map, b.set, info));
  EXPECT_FALSE(inspectPixel(img, 0, -1, b.map, b.set, info));
}

TEST(PixelInspector, ABoxPaintsItsPixelsCells) {
  color::MapBundle b = color::bundleFromSet(color::soccerModelSet());
  cv::Mat img(8, 8, CV_8UC3, cv::Scalar(110, 105, 100));
  img(cv::Rect(4, 4, 4, 4)).setTo(cv::Scalar(215, 128, 128));
  // The box reaches past the image: clipped. Its pixels have two colors, so two cells.
  const color::MapCorrection c = correctionOfBox(img, cv::Rect(3, 3, 10, 10), 4);
  EXPECT_EQ(c.label, 4);
  ASSERT_EQ(c.cells.size(), 2u);
  b.corrections.push_back(c);
  color::rebuildMap(b);
  const cv::Mat seg = color::segment(b.map, img);
  EXPECT_EQ(seg.at<uint8_t>(0, 0), 4);  // every green pixel: its cell was painted pink
  EXPECT_EQ(seg.at<uint8_t>(7, 7), 4);
  EXPECT_TRUE(correctionOfBox(img, cv::Rect(20, 20, 3, 3), 1).cells.empty());
}

}  // namespace
}  // namespace cp::views
