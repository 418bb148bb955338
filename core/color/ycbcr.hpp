// YCbCr conventions and BGR/RGB -> YCbCr conversion. Every image in the color
// core is CV_8UC3 in (Y, Cb, Cr) channel order; this is the one place that
// decides how ordinary camera/photo pixels get there.
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace cp::color {

// BT.601 coefficients in two ranges:
//  kBt601Full    - JPEG/JFIF: Y, Cb, Cr all span 0..255 (default; what a JPEG decoder undid).
//  kBt601Limited - "studio" range: Y in 16..235, Cb/Cr in 16..240 (what many camera drivers emit).
enum class YcbcrConvention : uint8_t { kBt601Full = 0, kBt601Limited = 1 };

std::string conventionName(YcbcrConvention c);             // "bt601-full" / "bt601-limited"
YcbcrConvention parseConvention(const std::string& name);  // throws InputError on unknown names

enum class ChannelOrder { kBgr, kRgb };

// Converts an 8-bit 3-channel BGR or RGB image to YCbCr (Y, Cb, Cr). Fixed-point
// with rounding, so results are identical on every machine.
cv::Mat toYcbcr(const cv::Mat& image, ChannelOrder order = ChannelOrder::kBgr,
                YcbcrConvention conv = YcbcrConvention::kBt601Full);

// Inverse, used for display (e.g. atlas slices); values are clamped to 0..255.
cv::Mat ycbcrToBgr(const cv::Mat& ycbcr, YcbcrConvention conv = YcbcrConvention::kBt601Full);

}  // namespace cp::color
