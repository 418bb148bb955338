#include "chromaplan/color/segment.hpp"

#include <stdexcept>

namespace cp::color {

void segment(const ColorMap& map, const cv::Mat& ycbcr, cv::Mat& labels) {
  if (ycbcr.type() != CV_8UC3) throw std::invalid_argument("segment: expected CV_8UC3 YCbCr image");
  labels.create(ycbcr.size(), CV_8UC1);
  const uint8_t* table = map.data();
  int rows = ycbcr.rows, cols = ycbcr.cols;
  if (ycbcr.isContinuous() && labels.isContinuous()) {
    cols *= rows;
    rows = 1;
  }
  for (int r = 0; r < rows; ++r) {
    const uint8_t* s = ycbcr.ptr<uint8_t>(r);
    uint8_t* d = labels.ptr<uint8_t>(r);
    // One table read per pixel; the index drops each channel's low bit.
    // Four pixels per step so the independent table reads overlap.
    auto idx = [](const uint8_t* p) {
      return (static_cast<uint32_t>(p[0] >> 1) << 14) | (static_cast<uint32_t>(p[1] >> 1) << 7) |
             static_cast<uint32_t>(p[2] >> 1);
    };
    int x = 0;
    for (; x + 4 <= cols; x += 4, s += 12) {
      const uint32_t i0 = idx(s), i1 = idx(s + 3), i2 = idx(s + 6), i3 = idx(s + 9);
      d[x] = table[i0];
      d[x + 1] = table[i1];
      d[x + 2] = table[i2];
      d[x + 3] = table[i3];
    }
    for (; x < cols; ++x, s += 3) d[x] = table[idx(s)];
  }
}

cv::Mat segment(const ColorMap& map, const cv::Mat& ycbcr) {
  cv::Mat labels;
  segment(map, ycbcr, labels);
  return labels;
}

namespace {
cv::Vec3b hatchPixel(int x, int y, const cv::Vec3b& photo) {
  if ((x + y) % kHatchPeriod < kHatchWidth) return cv::Vec3b(kHatchGrey, kHatchGrey, kHatchGrey);
  cv::Vec3b out;
  for (int c = 0; c < 3; ++c) out[c] = cv::saturate_cast<uint8_t>(kHatchDim * photo[c]);
  return out;
}
}  // namespace

cv::Mat renderLabels(const ColorModelSet& set, const cv::Mat& labels, const cv::Mat& under, double alpha,
                     UnknownStyle unknown) {
  if (labels.type() != CV_8UC1) throw std::invalid_argument("renderLabels: expected CV_8UC1 labels");
  const bool blend = !under.empty();
  if (blend && (under.type() != CV_8UC3 || under.size() != labels.size()))
    throw std::invalid_argument("renderLabels: underlay must be BGR of the label image's size");
  cv::Vec3b lut[256];
  for (int i = 0; i < 256; ++i) lut[i] = cv::Vec3b(0, 0, 0);
  for (size_t k = 1; k <= set.size(); ++k) {
    const Rgb c = set.at(static_cast<Label>(k)).display;
    lut[k] = cv::Vec3b(c.b, c.g, c.r);
  }
  cv::Mat out(labels.size(), CV_8UC3);
  for (int y = 0; y < labels.rows; ++y) {
    const uint8_t* l = labels.ptr<uint8_t>(y);
    cv::Vec3b* o = out.ptr<cv::Vec3b>(y);
    const cv::Vec3b* u = blend ? under.ptr<cv::Vec3b>(y) : nullptr;
    for (int x = 0; x < labels.cols; ++x) {
      if (!blend) {
        o[x] = lut[l[x]];
      } else if (l[x] == 0) {
        o[x] = unknown == UnknownStyle::kHatch ? hatchPixel(x, y, u[x]) : u[x];
      } else {
        for (int c = 0; c < 3; ++c) o[x][c] = cv::saturate_cast<uint8_t>(alpha * lut[l[x]][c] + (1 - alpha) * u[x][c]);
      }
    }
  }
  return out;
}

}  // namespace cp::color
