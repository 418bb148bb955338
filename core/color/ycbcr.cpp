#include "chromaplan/color/ycbcr.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "chromaplan/util/errors.hpp"

namespace cp::color {

std::string conventionName(YcbcrConvention c) {
  return c == YcbcrConvention::kBt601Limited ? "bt601-limited" : "bt601-full";
}

YcbcrConvention parseConvention(const std::string& name) {
  if (name == "bt601-full" || name == "full" || name == "jpeg") return YcbcrConvention::kBt601Full;
  if (name == "bt601-limited" || name == "limited" || name == "studio") return YcbcrConvention::kBt601Limited;
  throw InputError("unknown YCbCr convention '" + name + "' (expected bt601-full or bt601-limited)");
}

namespace {

// Row-major 3x3 matrix (rows Y, Cb, Cr; columns R, G, B) and offsets.
struct Coeffs {
  double m[3][3];
  double off[3];
};

Coeffs coeffs(YcbcrConvention conv) {
  if (conv == YcbcrConvention::kBt601Full)
    return {{{0.299, 0.587, 0.114}, {-0.168736, -0.331264, 0.5}, {0.5, -0.418688, -0.081312}}, {0, 128, 128}};
  // Studio range: full-range matrix scaled by 219/255 (luma) and 224/255 (chroma).
  const double ky = 219.0 / 255.0, kc = 224.0 / 255.0;
  return {{{0.299 * ky, 0.587 * ky, 0.114 * ky},
           {-0.168736 * kc, -0.331264 * kc, 0.5 * kc},
           {0.5 * kc, -0.418688 * kc, -0.081312 * kc}},
          {16, 128, 128}};
}

// Per-input-value tables in 16.16 fixed point: out = (t[R]+t[G]+t[B] + off) >> 16.
// Integer sums keep the conversion exact and reproducible.
struct Tables {
  std::array<std::array<int32_t, 256>, 9> t;  // [row*3+col][value]
  int32_t off[3];
};

Tables makeTables(YcbcrConvention conv) {
  Coeffs c = coeffs(conv);
  Tables tb{};
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k)
      for (int v = 0; v < 256; ++v) tb.t[r * 3 + k][v] = static_cast<int32_t>(std::lround(c.m[r][k] * v * 65536.0));
    tb.off[r] = static_cast<int32_t>(std::lround(c.off[r] * 65536.0)) + 32768;  // +0.5 rounds
  }
  return tb;
}

const Tables& tables(YcbcrConvention conv) {
  static const Tables full = makeTables(YcbcrConvention::kBt601Full);
  static const Tables limited = makeTables(YcbcrConvention::kBt601Limited);
  return conv == YcbcrConvention::kBt601Limited ? limited : full;
}

inline uint8_t clamp8(int32_t v) {
  return static_cast<uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
}

}  // namespace

cv::Mat toYcbcr(const cv::Mat& image, ChannelOrder order, YcbcrConvention conv) {
  if (image.type() != CV_8UC3) throw std::invalid_argument("toYcbcr: expected an 8-bit 3-channel image");
  const Tables& tb = tables(conv);
  const int ri = order == ChannelOrder::kBgr ? 2 : 0, bi = 2 - ri;
  cv::Mat out(image.size(), CV_8UC3);
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* s = image.ptr<uint8_t>(y);
    uint8_t* d = out.ptr<uint8_t>(y);
    for (int x = 0; x < image.cols; ++x, s += 3, d += 3) {
      const int R = s[ri], G = s[1], B = s[bi];
      for (int r = 0; r < 3; ++r)
        d[r] = clamp8((tb.t[r * 3][R] + tb.t[r * 3 + 1][G] + tb.t[r * 3 + 2][B] + tb.off[r]) >> 16);
    }
  }
  return out;
}

cv::Mat ycbcrToBgr(const cv::Mat& ycbcr, YcbcrConvention conv) {
  if (ycbcr.type() != CV_8UC3) throw std::invalid_argument("ycbcrToBgr: expected an 8-bit 3-channel image");
  // Invert the forward matrix numerically so both directions share one definition.
  Coeffs c = coeffs(conv);
  cv::Matx33d m(c.m[0][0], c.m[0][1], c.m[0][2], c.m[1][0], c.m[1][1], c.m[1][2], c.m[2][0], c.m[2][1], c.m[2][2]);
  cv::Matx33d inv = m.inv();
  cv::Mat out(ycbcr.size(), CV_8UC3);
  for (int y = 0; y < ycbcr.rows; ++y) {
    const uint8_t* s = ycbcr.ptr<uint8_t>(y);
    uint8_t* d = out.ptr<uint8_t>(y);
    for (int x = 0; x < ycbcr.cols; ++x, s += 3, d += 3) {
      cv::Vec3d v(s[0] - c.off[0], s[1] - c.off[1], s[2] - c.off[2]);
      cv::Vec3d rgb = inv * v;
      d[0] = clamp8(static_cast<int32_t>(std::lround(rgb[2])));
      d[1] = clamp8(static_cast<int32_t>(std::lround(rgb[1])));
      d[2] = clamp8(static_cast<int32_t>(std::lround(rgb[0])));
    }
  }
  return out;
}

}  // namespace cp::color
