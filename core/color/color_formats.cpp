#include "chromaplan/color/color_formats.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "chromaplan/util/errors.hpp"

namespace cp::color {

// Each format's entry lives in its own file, beside its codec.
ColorFormat cpmapFormat();
ColorFormat colFormat();
ColorFormat cmvisionFormat();
ColorFormat sslLutFormat();
ColorFormat pngAtlasFormat();
ColorFormat jsonStatsFormat();

const std::vector<ColorFormat>& colorFormats() {
  static const std::vector<ColorFormat> table = {cpmapFormat(),  colFormat(),      cmvisionFormat(),
                                                 sslLutFormat(), pngAtlasFormat(), jsonStatsFormat()};
  return table;
}

const ColorFormat* findColorFormat(const std::string& name) {
  for (const ColorFormat& f : colorFormats())
    if (f.name == name) return &f;
  return nullptr;
}

double optionDouble(const FormatOptions& o, const std::string& name, double fallback) {
  const auto it = o.find(name);
  if (it == o.end()) return fallback;
  try {
    size_t used = 0;
    const double v = std::stod(it->second, &used);
    if (used == it->second.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw InputError("--" + name + ": '" + it->second + "' is not a number");
}

long optionInt(const FormatOptions& o, const std::string& name, long fallback, long lo, long hi) {
  const auto it = o.find(name);
  if (it == o.end()) return fallback;
  long v = 0;
  try {
    size_t used = 0;
    v = std::stol(it->second, &used);
    if (used != it->second.size()) v = lo - 1;
  } catch (const std::exception&) {
    v = lo - 1;
  }
  if (v < lo || v > hi)
    throw InputError("--" + name + ": '" + it->second + "' must be an integer " + std::to_string(lo) + ".." +
                     std::to_string(hi));
  return v;
}

std::string optionChoice(const FormatOptions& o, const std::string& name, const std::vector<std::string>& choices) {
  const auto it = o.find(name);
  if (it == o.end()) return choices.front();
  for (const std::string& c : choices)
    if (it->second == c) return c;
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : "|") + c;
  throw InputError("--" + name + ": '" + it->second + "' must be " + list);
}

bool optionFlag(const FormatOptions& o, const std::string& name) {
  return o.count(name) != 0;
}

std::vector<std::string> optionList(const FormatOptions& o, const std::string& name) {
  std::vector<std::string> items;
  const auto it = o.find(name);
  if (it == o.end()) return items;
  for (size_t s = 0; s <= it->second.size();) {
    const size_t e = std::min(it->second.find(',', s), it->second.size());
    items.push_back(it->second.substr(s, e - s));
    s = e + 1;
  }
  return items;
}

bool isLearnt(const MapBundle& b, Label label) {
  if (b.set.at(label).stats.count() > 0) return true;
  const uint8_t* t = b.map.data();
  for (size_t i = 0; i < ColorMap::kCells; ++i)
    if (t[i] == label) return true;
  return false;
}

std::string nameKey(const std::string& name) {
  std::string key;
  for (char ch : name)
    if (std::isalnum(static_cast<unsigned char>(ch)))
      key += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return key;
}

std::string rangeComment(YcbcrConvention c) {
  return c == YcbcrConvention::kBt601Limited
             ? "values: ycbcr-bt601-limited (studio range: Y 16..235, Cb/Cr 16..240; U = Cb, V = Cr)"
             : "values: ycbcr-bt601-full (JPEG range: Y, Cb, Cr 0..255; U = Cb, V = Cr)";
}

}  // namespace cp::color
