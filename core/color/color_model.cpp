#include "chromaplan/color/color_model.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <stdexcept>

#include "chromaplan/util/errors.hpp"

namespace cp::color {

namespace {
// Strict UTF-8 (RFC 3629): no overlong forms, no surrogates, nothing above U+10FFFF.
bool validUtf8(const std::string& s) {
  size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n = 0;
    uint32_t cp = 0, min = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1, cp = c & 0x1F, min = 0x80;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2, cp = c & 0x0F, min = 0x800;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3, cp = c & 0x07, min = 0x10000;
    } else {
      return false;
    }
    if (i + n >= s.size()) return false;
    for (int k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n + 1;
  }
  return true;
}
}  // namespace

void checkColorName(const std::string& name) {
  if (name.empty()) throw InputError("color name must not be empty");
  for (size_t i = 0; i < name.size(); ++i)
    if (static_cast<unsigned char>(name[i]) < 0x20 || name[i] == 0x7f)  // not echoed: NUL would cut the message
      throw InputError("color name contains a control character (NUL, tab, newline, ...) at byte " + std::to_string(i));
  if (!validUtf8(name)) throw InputError("color name is not valid UTF-8");
}

Label ColorModelSet::add(const std::string& name, Rgb display) {
  checkColorName(name);
  if (find(name) != 0) throw InputError("duplicate color name '" + name + "'");
  if (colors_.size() >= static_cast<size_t>(kMaxColors))
    throw InputError("too many colors (max " + std::to_string(kMaxColors) + ") adding '" + name + "'");
  ColorModel m;
  m.name = name;
  m.display = display;
  colors_.push_back(std::move(m));
  return static_cast<Label>(colors_.size());
}

Label ColorModelSet::find(const std::string& name) const {
  for (size_t i = 0; i < colors_.size(); ++i)
    if (colors_[i].name == name) return static_cast<Label>(i + 1);
  return 0;
}

ColorModel& ColorModelSet::at(Label label) {
  if (label == 0 || label > colors_.size()) throw std::out_of_range("color label out of range");
  return colors_[label - 1];
}

const ColorModel& ColorModelSet::at(Label label) const {
  if (label == 0 || label > colors_.size()) throw std::out_of_range("color label out of range");
  return colors_[label - 1];
}

bool ColorModelSet::inMap(Label label) const {
  const ColorModel& m = at(label);
  return m.enabled && m.stats.count() > 0;
}

double ColorModelSet::variance(Label label, int ch) const {
  const double floor = ch == 0 ? std::max(params.varianceFloor, params.lumaVarianceFloor) : params.varianceFloor;
  return std::max(at(label).stats.variance(ch), floor);
}

std::array<double, 3> ColorModelSet::intensityRay(Label label) const {
  const ColorModel& m = at(label);
  const double black[3] = {convention == YcbcrConvention::kBt601Limited ? 16.0 : 0.0, 128.0, 128.0};
  std::array<double, 3> v{};
  for (int c = 0; c < 3; ++c)
    v[c] = params.intensitySpread > 0 ? params.intensitySpread * (m.stats.mean(c) - black[c]) : 0.0;
  return v;
}

double ColorModelSet::marginalVariance(Label label, int ch) const {
  const double v = intensityRay(label)[ch];
  return variance(label, ch) + v * v;
}

double ColorModelSet::mahalanobis2(Label label, double y, double cb, double cr) const {
  return Mahalanobis2(*this, label)(y, cb, cr);
}

Mahalanobis2::Mahalanobis2(const ColorModelSet& set, Label label) {
  const ColorModel& m = set.at(label);
  const std::array<double, 3> v = set.intensityRay(label);
  double vv = 0;
  for (int c = 0; c < 3; ++c) {
    mean_[c] = m.stats.mean(c);
    var_[c] = set.variance(label, c);
    ray_[c] = v[c];
    vv += v[c] * v[c] / var_[c];
  }
  rayDenominator_ = 1 + vv;
}

double Mahalanobis2::logNorm() const {
  return -1.5 * std::log(2.0 * M_PI) - 0.5 * (std::log(var_[0] * var_[1] * var_[2]) + std::log(rayDenominator_));
}

Rgb defaultDisplayColor(const std::string& name) {
  static const std::map<std::string, Rgb> known = {
      {"white", {255, 255, 255}}, {"green", {0, 160, 0}},           {"field_green", {0, 160, 0}},
      {"orange", {255, 128, 0}},  {"pink", {255, 105, 180}},        {"blue", {0, 80, 255}},
      {"yellow", {255, 230, 0}},  {"robot_white", {200, 200, 220}}, {"red", {220, 0, 0}},
      {"black", {40, 40, 40}},    {"cyan", {0, 220, 220}},          {"magenta", {220, 0, 220}}};
  std::string lower;
  for (char ch : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (auto it = known.find(lower); it != known.end()) return it->second;
  // FNV-1a of the name -> a bright-ish color, stable across runs.
  uint32_t h = 2166136261u;
  for (char ch : name) h = (h ^ static_cast<uint8_t>(ch)) * 16777619u;
  return {static_cast<uint8_t>(64 + (h & 0xBF)), static_cast<uint8_t>(64 + ((h >> 8) & 0xBF)),
          static_cast<uint8_t>(64 + ((h >> 16) & 0xBF))};
}

}  // namespace cp::color
