#include "chromaplan/color/cmvision_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "chromaplan/util/errors.hpp"

namespace cp::color {

YuvBox boxForColor(const MapBundle& b, Label label, double k) {
  YuvBox box{};
  const ColorModel& c = b.set.at(label);
  if (c.stats.count() > 0) {
    for (int ch = 0; ch < 3; ++ch) {
      const double s = std::sqrt(b.set.variance(label, ch)), m = c.stats.mean(ch);
      box.lo[ch] = std::clamp(static_cast<int>(std::lround(m - k * s)), 0, 255);
      box.hi[ch] = std::clamp(static_cast<int>(std::lround(m + k * s)), 0, 255);
    }
    return box;
  }
  int lo[3] = {128, 128, 128}, hi[3] = {-1, -1, -1};
  for (int iy = 0; iy < ColorMap::kSide; ++iy)
    for (int icb = 0; icb < ColorMap::kSide; ++icb)
      for (int icr = 0; icr < ColorMap::kSide; ++icr)
        if (b.map.cell(iy, icb, icr) == label) {
          const int v[3] = {iy, icb, icr};
          for (int ch = 0; ch < 3; ++ch) {
            lo[ch] = std::min(lo[ch], v[ch]);
            hi[ch] = std::max(hi[ch], v[ch]);
          }
        }
  for (int ch = 0; ch < 3; ++ch) {
    box.lo[ch] = hi[ch] < 0 ? 1 : 2 * lo[ch];  // empty color -> lo > hi (skipped on export)
    box.hi[ch] = hi[ch] < 0 ? 0 : 2 * hi[ch] + 1;
  }
  return box;
}

std::string encodeCmvision(const MapBundle& b, double k) {
  std::ostringstream colors, thresholds;
  colors << "[Colors]\n";
  thresholds << "[Thresholds]\n";
  char buf[160];
  for (size_t l = 1; l <= b.set.size(); ++l) {
    const Label label = static_cast<Label>(l);
    const ColorModel& c = b.set.at(label);
    if (!c.enabled) continue;
    const YuvBox box = boxForColor(b, label, k);
    if (box.lo[0] > box.hi[0]) continue;  // no cells: CMVision cannot express an empty box
    std::snprintf(buf, sizeof buf, "(%3d,%3d,%3d) 0.5000 4 %s\n", c.display.r, c.display.g, c.display.b,
                  c.name.c_str());
    colors << buf;
    std::snprintf(buf, sizeof buf, "(%3d:%3d,%3d:%3d,%3d:%3d)\n", box.lo[0], box.hi[0], box.lo[1], box.hi[1], box.lo[2],
                  box.hi[2]);
    thresholds << buf;
  }
  return colors.str() + "\n" + thresholds.str();
}

void rasterizeBoxes(const std::vector<YuvBox>& boxes, ColorMap& map) {
  uint32_t cls[3][ColorMap::kSide] = {};
  for (size_t k = 0; k < boxes.size(); ++k)
    for (int ch = 0; ch < 3; ++ch)
      for (int i = 0; i < ColorMap::kSide; ++i)
        if (boxes[k].lo[ch] <= 2 * i + 1 && 2 * i <= boxes[k].hi[ch]) cls[ch][i] |= 1u << k;
  for (int iy = 0; iy < ColorMap::kSide; ++iy)
    for (int icb = 0; icb < ColorMap::kSide; ++icb) {
      const uint32_t m2 = cls[0][iy] & cls[1][icb];
      for (int icr = 0; icr < ColorMap::kSide; ++icr) {
        const uint32_t m = m2 & cls[2][icr];
        map.cell(iy, icb, icr) = m ? static_cast<Label>(__builtin_ctz(m) + 1) : 0;
      }
    }
}

namespace {
std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : s.substr(a, e - a + 1);
}
}  // namespace

MapBundle decodeCmvision(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line, section;
  struct Entry {
    Rgb rgb;
    std::string name;
  };
  std::vector<Entry> colors;
  std::vector<YuvBox> boxes;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = trim(line);
    const std::string where = source + ":" + std::to_string(lineNo);
    if (t.empty() || t[0] == '#' || t[0] == ';') continue;
    if (t[0] == '[') {
      section = t;
      if (section != "[Colors]" && section != "[Thresholds]")
        throw InputError(where + ": unknown section " + section + " (expected [Colors] or [Thresholds])");
      continue;
    }
    if (section == "[Colors]") {
      int r, g, b, expected, used = 0;
      double merge;
      if (std::sscanf(t.c_str(), " ( %d , %d , %d ) %lf %d %n", &r, &g, &b, &merge, &expected, &used) != 5 || used == 0)
        throw InputError(where + ": [Colors] line must be '(R,G,B) merge expected_num Name'");
      if (r < 0 || r > 255 || g < 0 || g > 255 || b < 0 || b > 255)
        throw InputError(where + ": RGB component out of 0..255");
      const std::string name = trim(t.substr(static_cast<size_t>(used)));
      if (name.empty()) throw InputError(where + ": color name missing");
      colors.push_back({{static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)}, name});
    } else if (section == "[Thresholds]") {
      YuvBox box;
      int used = 0;
      if (std::sscanf(t.c_str(), " ( %d : %d , %d : %d , %d : %d ) %n", &box.lo[0], &box.hi[0], &box.lo[1], &box.hi[1],
                      &box.lo[2], &box.hi[2], &used) != 6 ||
          used == 0 || static_cast<size_t>(used) != t.size())
        throw InputError(where + ": [Thresholds] line must be '(ylo:yhi, ulo:uhi, vlo:vhi)'");
      for (int ch = 0; ch < 3; ++ch)
        if (box.lo[ch] < 0 || box.hi[ch] > 255 || box.lo[ch] > box.hi[ch])
          throw InputError(where + ": threshold range must satisfy 0 <= lo <= hi <= 255");
      boxes.push_back(box);
    } else {
      throw InputError(where + ": content before any [Colors]/[Thresholds] section");
    }
  }
  if (colors.empty()) throw InputError(source + ": no [Colors] entries");
  if (colors.size() != boxes.size())
    throw InputError(source + ": " + std::to_string(colors.size()) + " [Colors] lines but " +
                     std::to_string(boxes.size()) + " [Thresholds] lines");
  MapBundle b;
  for (const Entry& e : colors) {
    try {
      b.set.add(e.name, e.rgb);
    } catch (const InputError& err) {
      throw InputError(source + ": [Colors]: " + err.what());
    }
  }
  rasterizeBoxes(boxes, b.map);
  return b;
}

}  // namespace cp::color
