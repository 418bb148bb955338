#include "chromaplan/color/atlas.hpp"

#include <opencv2/imgproc.hpp>
#include <string>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/color/file_io.hpp"

namespace cp::color {

cv::Mat renderAtlas(const MapBundle& b, int scale) {
  constexpr int kCols = 4, kRows = 4, kCaption = 18, kPad = 6, kLegendRow = 18;
  const int side = ColorMap::kSide * scale;
  const int cellW = side + kPad, cellH = side + kCaption + kPad;
  const int legendH = kLegendRow * static_cast<int>(b.set.size() + 1) + kPad;
  cv::Mat img(kRows * cellH + legendH, kCols * cellW + kPad, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Vec3b lut[256];
  for (auto& v : lut) v = cv::Vec3b(40, 40, 40);
  for (size_t k = 1; k <= b.set.size(); ++k) {
    const Rgb c = b.set.at(static_cast<Label>(k)).display;
    lut[k] = cv::Vec3b(c.b, c.g, c.r);
  }
  for (int s = 0; s < kCols * kRows; ++s) {
    const int iy = 4 + 8 * s;
    const int ox = kPad + (s % kCols) * cellW, oy = kPad + (s / kCols) * cellH;
    cv::putText(img, "Y=" + std::to_string(2 * iy) + ".." + std::to_string(2 * iy + 1), {ox, oy + 13},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    for (int icr = 0; icr < ColorMap::kSide; ++icr)
      for (int icb = 0; icb < ColorMap::kSide; ++icb) {
        const cv::Vec3b c = lut[b.map.cell(iy, icb, icr)];
        const int px = ox + icb * scale, py = oy + kCaption + (ColorMap::kSide - 1 - icr) * scale;
        img(cv::Rect(px, py, scale, scale)).setTo(cv::Scalar(c[0], c[1], c[2]));
      }
  }
  int ly = kRows * cellH + kPad;
  cv::putText(img, "x: Cb 0..255, up: Cr 0..255; grey = unknown (0)", {kPad, ly + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (size_t k = 1; k <= b.set.size(); ++k) {
    ly += kLegendRow;
    const cv::Vec3b c = lut[k];
    cv::rectangle(img, cv::Rect(kPad, ly, 12, 12), cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
    cv::rectangle(img, cv::Rect(kPad, ly, 12, 12), cv::Scalar(0, 0, 0), 1);
    cv::putText(img, std::to_string(k) + " " + b.set.at(static_cast<Label>(k)).name, {kPad + 18, ly + 11},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return img;
}

ColorFormat pngAtlasFormat() {
  ColorFormat f;
  f.name = "png";
  f.runFile = "colormap_atlas.png";
  f.summary = "atlas of Cb x Cr slices at 16 Y values (for people; export only)";
  f.exportOptions = {{"scale", "N", "atlas pixels per cell, 1..8 (default 2)"}};
  f.encode = [](const MapBundle& b, const FormatOptions& o) {
    const int scale = static_cast<int>(optionInt(o, "scale", 2, 1, 8));
    return Encoded{encodeImage(renderAtlas(b, scale), ".png", "atlas"), {}};
  };
  return f;
}

}  // namespace cp::color
