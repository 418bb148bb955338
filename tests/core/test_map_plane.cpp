// Planes and extents of the color map (core/color/map_plane.hpp), the data of the
// GUI's 2D color space projections.
#include <gtest/gtest.h>

#include <stdexcept>

#include "chromaplan/color/map_plane.hpp"

using namespace cp::color;

namespace {

// Three marked cells, one per label, so every orientation mistake shows.
ColorMap threeCells() {
  ColorMap m;
  m.cell(10, 20, 30) = 1;   // Y 20..21, Cb 40..41, Cr 60..61
  m.cell(10, 90, 5) = 2;    // same Y plane
  m.cell(100, 20, 30) = 3;  // same Cb, Cr as label 1, brighter
  return m;
}

}  // namespace

TEST(MapPlane, CbCrPlaneAtLuma) {
  const ColorMap m = threeCells();
  // across Cb, up Cr, through Y = 21 (cell 10): column = Cb cell, row = 127 - Cr cell.
  const cv::Mat p = mapPlane(m, 1, 2, 0, 21);
  ASSERT_EQ(p.rows, ColorMap::kSide);
  ASSERT_EQ(p.cols, ColorMap::kSide);
  ASSERT_EQ(p.type(), CV_8UC1);
  EXPECT_EQ(p.at<uint8_t>(127 - 30, 20), 1);
  EXPECT_EQ(p.at<uint8_t>(127 - 5, 90), 2);
  EXPECT_EQ(cv::countNonZero(p), 2);  // label 3 is on another luma plane
  EXPECT_EQ(cv::countNonZero(mapPlane(m, 1, 2, 0, 22)), 0);
  EXPECT_EQ(mapPlane(m, 1, 2, 0, 200).at<uint8_t>(127 - 30, 20), 3);
}

TEST(MapPlane, PlanesAlongLuma) {
  const ColorMap m = threeCells();
  // Y across, Cb up, through Cr = 60: labels 1 and 3 side by side along Y.
  const cv::Mat ycb = mapPlane(m, 0, 1, 2, 60);
  EXPECT_EQ(ycb.at<uint8_t>(127 - 20, 10), 1);
  EXPECT_EQ(ycb.at<uint8_t>(127 - 20, 100), 3);
  EXPECT_EQ(cv::countNonZero(ycb), 2);
  // Y across, Cr up, through Cb = 180 (cell 90): label 2 only.
  const cv::Mat ycr = mapPlane(m, 0, 2, 1, 180);
  EXPECT_EQ(ycr.at<uint8_t>(127 - 5, 10), 2);
  EXPECT_EQ(cv::countNonZero(ycr), 1);
}

TEST(MapPlane, ValueIsClampedAndChannelsChecked) {
  ColorMap m;
  m.cell(127, 0, 0) = 4;
  m.cell(0, 0, 0) = 5;
  EXPECT_EQ(mapPlane(m, 1, 2, 0, 999).at<uint8_t>(127, 0), 4);
  EXPECT_EQ(mapPlane(m, 1, 2, 0, -7).at<uint8_t>(127, 0), 5);
  EXPECT_THROW(mapPlane(m, 1, 1, 0, 0), std::invalid_argument);
  EXPECT_THROW(mapPlane(m, 0, 1, 3, 0), std::invalid_argument);
}

TEST(LabelledBounds, EmptyMapHasNone) {
  EXPECT_FALSE(labelledBounds(ColorMap{}).has_value());
}

TEST(LabelledBounds, CoversEveryLabelledCellsFullExtent) {
  const auto b = labelledBounds(threeCells());
  ASSERT_TRUE(b);
  EXPECT_EQ(b->lo, (std::array<int, 3>{20, 40, 10}));
  EXPECT_EQ(b->hi, (std::array<int, 3>{201, 181, 61}));
  ColorMap corner;
  corner.cell(127, 127, 127) = 1;
  const auto c = labelledBounds(corner);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->lo, (std::array<int, 3>{254, 254, 254}));
  EXPECT_EQ(c->hi, (std::array<int, 3>{255, 255, 255}));
}
