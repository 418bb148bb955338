// Segmentation must equal a per-pixel map lookup; YCbCr conversion must follow
// the documented BT.601 conventions.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/synthetic.hpp"
#include "chromaplan/util/errors.hpp"

using namespace cp::color;

TEST(Segment, EqualsPerPixelLookup) {
  MapBundle b = bundleFromSet(randomModelSet(6, 3));
  cv::Mat img(97, 131, CV_8UC3);
  cv::randu(img, 0, 256);
  cv::Mat big = syntheticScene(b.set, {200, 150}, 5);
  for (const cv::Mat& src : {img, big, cv::Mat(big(cv::Rect(3, 5, 101, 77)))}) {  // includes a non-continuous ROI
    cv::Mat labels = segment(b.map, src);
    ASSERT_EQ(labels.size(), src.size());
    ASSERT_EQ(labels.type(), CV_8UC1);
    for (int y = 0; y < src.rows; ++y)
      for (int x = 0; x < src.cols; ++x) {
        const cv::Vec3b p = src.at<cv::Vec3b>(y, x);
        ASSERT_EQ(labels.at<uint8_t>(y, x), b.map.data()[ColorMap::index(p[0], p[1], p[2])]) << x << "," << y;
      }
  }
}

TEST(Segment, SyntheticSceneMostlyCorrect) {
  MapBundle b = bundleFromSet(soccerModelSet());
  cv::Mat truth;
  cv::Mat img = syntheticScene(b.set, {320, 240}, 9, &truth);
  cv::Mat labels = segment(b.map, img);
  const double acc = static_cast<double>(cv::countNonZero(labels == truth)) / truth.total();
  EXPECT_GT(acc, 0.95);
}

TEST(Segment, RejectsWrongType) {
  ColorMap map;
  cv::Mat grey(10, 10, CV_8UC1);
  EXPECT_THROW(segment(map, grey), std::invalid_argument);
}

TEST(Ycbcr, FullRangeKnownValues) {
  cv::Mat bgr(1, 4, CV_8UC3);
  bgr.at<cv::Vec3b>(0) = {255, 255, 255};
  bgr.at<cv::Vec3b>(1) = {0, 0, 0};
  bgr.at<cv::Vec3b>(2) = {0, 0, 255};  // red
  bgr.at<cv::Vec3b>(3) = {255, 0, 0};  // blue
  cv::Mat y = toYcbcr(bgr);
  EXPECT_EQ(y.at<cv::Vec3b>(0), cv::Vec3b(255, 128, 128));
  EXPECT_EQ(y.at<cv::Vec3b>(1), cv::Vec3b(0, 128, 128));
  EXPECT_EQ(y.at<cv::Vec3b>(2), cv::Vec3b(76, 85, 255));
  EXPECT_EQ(y.at<cv::Vec3b>(3), cv::Vec3b(29, 255, 107));
  // RGB order gives the same result for the channel-swapped input.
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  EXPECT_EQ(cv::countNonZero(toYcbcr(rgb, ChannelOrder::kRgb).reshape(1) != y.reshape(1)), 0);
}

TEST(Ycbcr, LimitedRangeKnownValues) {
  cv::Mat bgr(1, 2, CV_8UC3);
  bgr.at<cv::Vec3b>(0) = {255, 255, 255};
  bgr.at<cv::Vec3b>(1) = {0, 0, 0};
  cv::Mat y = toYcbcr(bgr, ChannelOrder::kBgr, YcbcrConvention::kBt601Limited);
  EXPECT_EQ(y.at<cv::Vec3b>(0), cv::Vec3b(235, 128, 128));
  EXPECT_EQ(y.at<cv::Vec3b>(1), cv::Vec3b(16, 128, 128));
}

TEST(Ycbcr, FullRangeAgreesWithOpenCvWithinOne) {
  cv::Mat bgr(64, 64, CV_8UC3);
  cv::randu(bgr, 0, 256);
  cv::Mat ours = toYcbcr(bgr), cvYcrcb;
  cv::cvtColor(bgr, cvYcrcb, cv::COLOR_BGR2YCrCb);  // OpenCV order is Y, Cr, Cb
  for (int i = 0; i < 64 * 64; ++i) {
    const cv::Vec3b a = ours.at<cv::Vec3b>(i), b = cvYcrcb.at<cv::Vec3b>(i);
    ASSERT_LE(std::abs(a[0] - b[0]), 1);
    ASSERT_LE(std::abs(a[1] - b[2]), 1);
    ASSERT_LE(std::abs(a[2] - b[1]), 1);
  }
  // And the inverse brings us back within rounding.
  cv::Mat back = ycbcrToBgr(ours);
  cv::Mat diff;
  cv::absdiff(back, bgr, diff);
  double mx;
  cv::minMaxLoc(diff.reshape(1), nullptr, &mx);
  EXPECT_LE(mx, 3);
}

TEST(Ycbcr, ConventionNames) {
  EXPECT_EQ(parseConvention("bt601-full"), YcbcrConvention::kBt601Full);
  EXPECT_EQ(parseConvention(conventionName(YcbcrConvention::kBt601Limited)), YcbcrConvention::kBt601Limited);
  EXPECT_THROW(parseConvention("bt709"), cp::InputError);
}

// Issue 10: with a photo underneath, unknown pixels were the photo itself, so an
// unlabelled field looked like a green-tinted one. kHatch draws them darkened under
// a grey diagonal hatch; kPhoto (the GUI's overlays) keeps the photo.
TEST(RenderLabels, HatchMakesUnknownDistinctFromThePhoto) {
  ColorModelSet set;
  set.add("green", {0, 200, 0});
  cv::Mat labels(16, 16, CV_8UC1, cv::Scalar(0));
  labels(cv::Rect(0, 0, 16, 4)).setTo(1);
  const cv::Mat photo(16, 16, CV_8UC3, cv::Scalar(60, 150, 70));  // a field-like BGR
  const cv::Vec3b p = photo.at<cv::Vec3b>(0, 0);

  const cv::Mat plain = renderLabels(set, labels, photo, 0.5);
  const cv::Mat hatched = renderLabels(set, labels, photo, 0.5, UnknownStyle::kHatch);
  EXPECT_EQ(plain.at<cv::Vec3b>(10, 10), p);
  EXPECT_EQ(hatched.at<cv::Vec3b>(0, 3), plain.at<cv::Vec3b>(0, 3)) << "labelled pixels blend as before";
  int stripes = 0;
  for (int y = 4; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const cv::Vec3b o = hatched.at<cv::Vec3b>(y, x);
      ASSERT_NE(o, p) << x << "," << y;
      ASSERT_NE(o, plain.at<cv::Vec3b>(0, 3)) << "unknown must not look like blended green";
      if ((x + y) % kHatchPeriod < kHatchWidth) {
        EXPECT_EQ(o, cv::Vec3b(kHatchGrey, kHatchGrey, kHatchGrey));
        ++stripes;
      } else {
        for (int c = 0; c < 3; ++c) EXPECT_LT(o[c], p[c]) << "darkened";
      }
    }
  EXPECT_EQ(stripes, 12 * 16 * kHatchWidth / kHatchPeriod);
  // Without a photo, unknown stays black in both styles.
  EXPECT_EQ(renderLabels(set, labels, cv::Mat(), 0.5, UnknownStyle::kHatch).at<cv::Vec3b>(10, 10), cv::Vec3b(0, 0, 0));
}
