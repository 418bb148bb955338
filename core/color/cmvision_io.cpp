#include "chromaplan/color/cmvision_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp::color {

namespace {

constexpr int kN = ColorMap::kSide;

// A box in cell units, inclusive.
struct CellBox {
  int lo[3], hi[3];
};

YuvBox toValues(const CellBox& c) {
  YuvBox b{};
  for (int ch = 0; ch < 3; ++ch) {
    b.lo[ch] = 2 * c.lo[ch];
    b.hi[ch] = 2 * c.hi[ch] + 1;
  }
  return b;
}

// Weights over the color's bounding box, with 3D prefix sums so any box's
// score is O(1): 0 for a cell an earlier box covers (CMVision gives it to the
// earlier color whatever this box does), else +1 for a cell of the color and
// -1 for any other cell.
class BoxScorer {
 public:
  BoxScorer(const ColorMap& map, const std::vector<uint8_t>& covered, Label label, const CellBox& bbox) : o_(bbox) {
    for (int ch = 0; ch < 3; ++ch) n_[ch] = bbox.hi[ch] - bbox.lo[ch] + 1;
    p_.assign(static_cast<size_t>(n_[0] + 1) * (n_[1] + 1) * (n_[2] + 1), 0);
    for (int y = 0; y < n_[0]; ++y)
      for (int u = 0; u < n_[1]; ++u)
        for (int v = 0; v < n_[2]; ++v) {
          const size_t i = ColorMap::cellIndex(o_.lo[0] + y, o_.lo[1] + u, o_.lo[2] + v);
          const int w = covered[i] ? 0 : map.data()[i] == label ? 1 : -1;
          at(y + 1, u + 1, v + 1) = w + at(y, u + 1, v + 1) + at(y + 1, u, v + 1) + at(y + 1, u + 1, v) -
                                    at(y, u, v + 1) - at(y, u + 1, v) - at(y + 1, u, v) + at(y, u, v);
        }
  }
  int dim(int ch) const { return n_[ch]; }
  // Score of the box [lo, hi] in bbox-relative cells.
  long score(const int lo[3], const int hi[3]) const {
    const int a = lo[0], b = lo[1], c = lo[2], x = hi[0] + 1, y = hi[1] + 1, z = hi[2] + 1;
    return at(x, y, z) - at(a, y, z) - at(x, b, z) - at(x, y, c) + at(a, b, z) + at(a, y, c) + at(x, b, c) -
           at(a, b, c);
  }
  int weight(int y, int u, int v) const {
    const int lo[3] = {y, u, v}, hi[3] = {y, u, v};
    return static_cast<int>(score(lo, hi));
  }

 private:
  long& at(int y, int u, int v) { return p_[(static_cast<size_t>(y) * (n_[1] + 1) + u) * (n_[2] + 1) + v]; }
  long at(int y, int u, int v) const { return p_[(static_cast<size_t>(y) * (n_[1] + 1) + u) * (n_[2] + 1) + v]; }
  CellBox o_;
  int n_[3];
  std::vector<long> p_;
};

// Exact maximum-score box: every (Y range, Cb range) pair, then Kadane over Cr.
CellBox exactBest(const BoxScorer& s) {
  const int ny = s.dim(0), nu = s.dim(1), nv = s.dim(2);
  long best = std::numeric_limits<long>::min(), bestVolume = 0;
  CellBox r{};
  std::vector<long> col(static_cast<size_t>(nu) * nv), run(nv);
  for (int y0 = 0; y0 < ny; ++y0) {
    std::fill(col.begin(), col.end(), 0);
    for (int y1 = y0; y1 < ny; ++y1) {
      for (int u = 0; u < nu; ++u)
        for (int v = 0; v < nv; ++v) col[static_cast<size_t>(u) * nv + v] += s.weight(y1, u, v);
      for (int u0 = 0; u0 < nu; ++u0) {
        std::fill(run.begin(), run.end(), 0);
        for (int u1 = u0; u1 < nu; ++u1) {
          // Kadane; dropping non-positive prefixes and keeping the first end keeps the
          // shortest range, and ties between ranges go to the smallest volume.
          const long area = static_cast<long>(y1 - y0 + 1) * (u1 - u0 + 1);
          long sum = 0;
          int start = 0;
          for (int v = 0; v < nv; ++v) {
            run[v] += col[static_cast<size_t>(u1) * nv + v];
            if (sum <= 0) sum = 0, start = v;
            sum += run[v];
            const long volume = area * (v - start + 1);
            if (sum > best || (sum == best && volume < bestVolume))
              best = sum, bestVolume = volume, r = {{y0, u0, start}, {y1, u1, v}};
          }
        }
      }
    }
  }
  return r;
}

// Coordinate ascent for very large boxes: move each face to its best position
// with the others fixed until nothing improves (a local optimum from the bbox).
CellBox ascentBest(const BoxScorer& s) {
  CellBox b{{0, 0, 0}, {s.dim(0) - 1, s.dim(1) - 1, s.dim(2) - 1}};
  long cur = s.score(b.lo, b.hi);
  for (bool moved = true; moved;) {
    moved = false;
    for (int ch = 0; ch < 3; ++ch)
      for (int side = 0; side < 2; ++side) {
        CellBox t = b;
        int& face = side == 0 ? t.lo[ch] : t.hi[ch];
        const int from = side == 0 ? 0 : b.lo[ch], to = side == 0 ? b.hi[ch] : s.dim(ch) - 1;
        for (face = from; face <= to; ++face) {
          const long sc = s.score(t.lo, t.hi);
          if (sc > cur) cur = sc, b = t, moved = true;
        }
      }
  }
  return b;
}

bool cellBounds(const ColorMap& map, Label label, CellBox& bb) {
  bb = {{kN, kN, kN}, {-1, -1, -1}};
  for (int iy = 0; iy < kN; ++iy)
    for (int icb = 0; icb < kN; ++icb)
      for (int icr = 0; icr < kN; ++icr)
        if (map.cell(iy, icb, icr) == label) {
          const int v[3] = {iy, icb, icr};
          for (int ch = 0; ch < 3; ++ch) bb.lo[ch] = std::min(bb.lo[ch], v[ch]), bb.hi[ch] = std::max(bb.hi[ch], v[ch]);
        }
  return bb.hi[0] >= 0;
}

std::string cmvisionName(const std::string& name) {
  std::string out = name;
  for (char& ch : out)
    if (ch == ' ') ch = '_';
  return out;
}

}  // namespace

namespace {
// The box with the most cells of the color minus the others (exact for
// ordinary colors, coordinate ascent for huge ones), false if it has no cells.
bool bestBox(const MapBundle& b, const std::vector<uint8_t>& covered, Label label, CellBox& box) {
  CellBox bb;
  if (!cellBounds(b.map, label, bb)) return false;
  const BoxScorer s(b.map, covered, label, bb);
  const double cost = 0.25 * s.dim(0) * s.dim(0) * s.dim(1) * s.dim(1) * s.dim(2);
  box = cost <= 1e8 ? exactBest(s) : ascentBest(s);
  for (int ch = 0; ch < 3; ++ch) box.lo[ch] += bb.lo[ch], box.hi[ch] += bb.lo[ch];
  return true;
}

CellBox toCells(const YuvBox& v) {
  CellBox c{};
  for (int ch = 0; ch < 3; ++ch) c.lo[ch] = (v.lo[ch] + 1) >> 1, c.hi[ch] = ((v.hi[ch] + 1) >> 1) - 1;
  return c;
}

void cover(std::vector<uint8_t>& covered, const CellBox& c) {
  for (int y = c.lo[0]; y <= c.hi[0]; ++y)
    for (int u = c.lo[1]; u <= c.hi[1]; ++u)
      for (int v = c.lo[2]; v <= c.hi[2]; ++v) covered[ColorMap::cellIndex(y, u, v)] = 1;
}
}  // namespace

YuvBox boxForColor(const MapBundle& b, Label label, double k) {
  const ColorModel& c = b.set.at(label);
  CellBox cells{};
  for (int ch = 0; ch < 3; ++ch) {
    const double s = std::sqrt(b.set.marginalVariance(label, ch)), m = c.stats.mean(ch);
    cells.lo[ch] = std::clamp(static_cast<int>(std::lround(m - k * s)), 0, 255) >> 1;
    cells.hi[ch] = std::clamp(static_cast<int>(std::lround(m + k * s)), 0, 255) >> 1;
  }
  return toValues(cells);
}

double boxAgreement(const MapBundle& b, const std::vector<YuvBox>& boxes, const std::vector<Label>& labels) {
  ColorMap boxed;
  rasterizeBoxes(boxes, boxed);
  size_t labelled = 0, agree = 0;
  const uint8_t *m = b.map.data(), *x = boxed.data();
  for (size_t i = 0; i < ColorMap::kCells; ++i) {
    const Label got = x[i] ? labels[x[i] - 1] : 0;
    if (m[i] == 0 && got == 0) continue;
    ++labelled;
    agree += m[i] == got;
  }
  return labelled ? static_cast<double>(agree) / static_cast<double>(labelled) : 1.0;
}

std::string encodeCmvision(const MapBundle& b, double k, std::vector<std::string>* notes) {
  std::vector<uint8_t> covered(ColorMap::kCells, 0);
  std::vector<CellBox> cells;
  std::vector<Label> labels;
  std::string unlearnt;
  for (size_t l = 1; l <= b.set.size(); ++l) {
    const Label label = static_cast<Label>(l);
    const ColorModel& c = b.set.at(label);
    CellBox box{};
    if (!isLearnt(b, label)) {
      unlearnt += (unlearnt.empty() ? "" : ", ") + c.name;
      continue;
    }
    if (k > 0 && c.stats.count() > 0 && b.set.inMap(label)) {
      box = toCells(boxForColor(b, label, k));
    } else if (!bestBox(b, covered, label, box)) {
      if (notes) notes->push_back("'" + c.name + "' has no cells in the map and is left out");
      continue;
    }
    cover(covered, box);
    cells.push_back(box);
    labels.push_back(label);
  }
  // Shrink each box to the cells it wins (first listed wins, as in CMVision):
  // the classification is unchanged, and an imported file exports as it was.
  std::vector<YuvBox> boxes;
  boxes.reserve(cells.size());
  for (const CellBox& c : cells) boxes.push_back(toValues(c));
  ColorMap won;
  rasterizeBoxes(boxes, won);
  std::vector<CellBox> tight(cells.size(), CellBox{{kN, kN, kN}, {-1, -1, -1}});
  for (int iy = 0; iy < kN; ++iy)
    for (int icb = 0; icb < kN; ++icb)
      for (int icr = 0; icr < kN; ++icr)
        if (const Label w = won.cell(iy, icb, icr)) {
          CellBox& t = tight[w - 1];
          const int v[3] = {iy, icb, icr};
          for (int ch = 0; ch < 3; ++ch) t.lo[ch] = std::min(t.lo[ch], v[ch]), t.hi[ch] = std::max(t.hi[ch], v[ch]);
        }
  std::ostringstream colors, thresholds;
  colors << "# chromaplan CMVision colors.txt; " << rangeComment(b.set.convention) << "\n";
  colors << "[Colors]\n";
  thresholds << "[Thresholds]\n";
  std::set<std::string> written;
  std::vector<YuvBox> finalBoxes;
  std::vector<Label> finalLabels;
  char buf[160];
  for (size_t i = 0; i < tight.size(); ++i) {
    const ColorModel& c = b.set.at(labels[i]);
    if (tight[i].hi[0] < 0) {
      if (notes) notes->push_back("'" + c.name + "' wins no cell against the colors before it and is left out");
      continue;
    }
    const std::string name = cmvisionName(c.name);
    if (name != c.name && notes)
      notes->push_back("'" + c.name + "' is written as '" + name + "' (CMVision names end at a space)");
    if (!written.insert(name).second)
      throw InputError("two colors are both written as '" + name + "' in CMVision; rename one");
    const YuvBox box = toValues(tight[i]);
    std::snprintf(buf, sizeof buf, "(%3d,%3d,%3d) 0.5000 4 %s\n", c.display.r, c.display.g, c.display.b, name.c_str());
    colors << buf;
    std::snprintf(buf, sizeof buf, "(%3d:%3d,%3d:%3d,%3d:%3d)\n", box.lo[0], box.hi[0], box.lo[1], box.hi[1], box.lo[2],
                  box.hi[2]);
    thresholds << buf;
    finalBoxes.push_back(box);
    finalLabels.push_back(labels[i]);
  }
  if (notes) {
    if (!unlearnt.empty()) notes->push_back("never learnt, left out: " + unlearnt);
    std::snprintf(buf, sizeof buf, "the boxes agree with the map on %.1f%% of the cells either labels",
                  100 * boxAgreement(b, finalBoxes, finalLabels));
    notes->push_back(buf);
  }
  return colors.str() + "\n" + thresholds.str();
}

void rasterizeBoxes(const std::vector<YuvBox>& boxes, ColorMap& map) {
  uint32_t cls[3][kN] = {};
  for (size_t k = 0; k < boxes.size(); ++k)
    for (int ch = 0; ch < 3; ++ch)
      for (int i = 0; i < kN; ++i)
        if (boxes[k].lo[ch] <= 2 * i && 2 * i + 1 <= boxes[k].hi[ch]) cls[ch][i] |= 1u << k;
  for (int iy = 0; iy < kN; ++iy)
    for (int icb = 0; icb < kN; ++icb) {
      const uint32_t m2 = cls[0][iy] & cls[1][icb];
      for (int icr = 0; icr < kN; ++icr) {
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

MapBundle decodeCmvision(const std::string& text, const std::string& source, std::vector<std::string>* warnings) {
  std::istringstream in(text);
  std::string line, section;
  struct Entry {
    Rgb rgb;
    std::string name;
  };
  std::vector<Entry> colors;
  std::vector<YuvBox> boxes;
  int lineNo = 0;
  YcbcrConvention convention = YcbcrConvention::kBt601Full;  // unless our own comment says otherwise
  bool previousWasColor = false;  // CMVision needs a blank line between a [Colors] entry and [Thresholds]
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = trim(line);
    const std::string where = source + ":" + std::to_string(lineNo);
    const bool afterColor = previousWasColor;
    previousWasColor = false;
    if (t.empty() || t[0] == '#' || t[0] == ';') continue;
    if (t[0] == '[') {
      section = t;
      if (section != "[Colors]" && section != "[Thresholds]")
        throw InputError(where + ": unknown section " + section + " (expected [Colors] or [Thresholds])");
      if (section == "[Thresholds]" && afterColor && warnings)
        warnings->push_back(where +
                            ": no blank line before [Thresholds]; CMVision's loadOptions then reads every "
                            "threshold as 0..0 (add one)");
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
      if (name.find_first_of(" \t") != std::string::npos)
        throw InputError(where + ": color name '" + name + "' contains a space (CMVision reads only its first word)");
      colors.push_back({{static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)}, name});
      previousWasColor = true;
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
  if (text.find("# chromaplan") != std::string::npos && text.find("ycbcr-bt601-limited") != std::string::npos)
    convention = YcbcrConvention::kBt601Limited;
  if (colors.size() != boxes.size())
    throw InputError(source + ": " + std::to_string(colors.size()) + " [Colors] lines but " +
                     std::to_string(boxes.size()) + " [Thresholds] lines");
  MapBundle b;
  b.set.convention = convention;
  for (size_t i = 0; i < colors.size(); ++i) {
    try {
      b.set.add(colors[i].name, colors[i].rgb);
    } catch (const InputError& err) {
      throw InputError(source + ": [Colors] entry " + std::to_string(i + 1) + ": " + err.what());
    }
  }
  rasterizeBoxes(boxes, b.map);
  return b;
}

ColorFormat cmvisionFormat() {
  ColorFormat f;
  f.name = "cmvision";
  f.runFile = "colors.txt";
  f.summary = "CMVision colors.txt: each color the YUV box that agrees best with the map's cells";
  f.exportOptions = {{"sigma", "K", "write the box mean +- K sigma instead (snapped to cells)"}};
  f.encode = [](const MapBundle& b, const FormatOptions& o) {
    const double k = optionDouble(o, "sigma", 0);
    if (o.count("sigma") && !(k > 0)) throw InputError("--sigma: must be > 0");
    Encoded e;
    const std::string text = encodeCmvision(b, k, &e.notes);
    e.bytes.assign(text.begin(), text.end());
    return e;
  };
  f.decode = [](const std::vector<uint8_t>& bytes, const std::string& source, const FormatOptions&) {
    Decoded d;
    d.bundle = decodeCmvision(std::string(bytes.begin(), bytes.end()), source, &d.warnings);
    return d;
  };
  return f;
}

}  // namespace cp::color
