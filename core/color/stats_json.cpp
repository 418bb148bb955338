#include "chromaplan/color/stats_json.hpp"

#include <cmath>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp::color {

using nlohmann::json;

namespace {

constexpr int kLeftOut = -1;

// The label each color gets in the file (kLeftOut if not written): never-learnt
// colors are left out unless includeUnlearnt or a correction names them.
std::vector<int> writtenLabels(const ColorModelSet& set, bool includeUnlearnt, const MapCorrections& corrections) {
  std::vector<bool> named(set.size() + 1, false);
  for (const MapCorrection& c : corrections) named[c.label] = true;
  std::vector<int> out(set.size() + 1, kLeftOut);
  out[0] = 0;
  int next = 1;
  for (size_t k = 1; k <= set.size(); ++k)
    if (includeUnlearnt || named[k] || set.at(static_cast<Label>(k)).stats.count() > 0) out[k] = next++;
  return out;
}

json colorsToJson(const ColorModelSet& set, const std::vector<int>& labels) {
  json colors = json::array();
  for (size_t k = 1; k <= set.size(); ++k) {
    const ColorModel& c = set.at(static_cast<Label>(k));
    const bool learnt = c.stats.count() > 0;
    if (labels[k] == kLeftOut) continue;
    json mean = json::array(), var = json::array();
    for (int ch = 0; ch < 3; ++ch) {
      mean.push_back(c.stats.mean(ch));
      var.push_back(c.stats.variance(ch));
    }
    colors.push_back({{"label", colors.size() + 1},
                      {"name", c.name},
                      {"display", {c.display.r, c.display.g, c.display.b}},
                      {"enabled", c.enabled},
                      {"learnt", learnt},
                      {"valid", c.valid && learnt},
                      {"count", c.stats.count()},
                      {"mean", mean},
                      {"variance", var}});
  }
  return colors;
}

json statsJson(const ColorModelSet& set, const json& colors, int version) {
  return {{"format", "chromaplan-color-stats"},
          {"version", version},
          {"color_space", "ycbcr-" + conventionName(set.convention)},
          {"channels", {"Y", "Cb", "Cr"}},
          {"unknown_bound", set.params.unknownBound},
          {"variance_floor", set.params.varianceFloor},
          {"luma_variance_floor", set.params.lumaVarianceFloor},
          {"intensity_spread", set.params.intensitySpread},
          {"colors", colors}};
}

}  // namespace

json statsToJson(const ColorModelSet& set, bool includeUnlearnt) {
  return statsJson(set, colorsToJson(set, writtenLabels(set, includeUnlearnt, {})), 1);
}

json mapToJson(const MapBundle& b, bool includeUnlearnt) {
  const std::vector<int> labels = writtenLabels(b.set, includeUnlearnt, b.corrections);
  json j = statsJson(b.set, colorsToJson(b.set, labels), b.corrections.empty() ? 1 : 2);
  if (b.corrections.empty()) return j;
  json list = json::array();
  for (const MapCorrection& c : b.corrections) {
    json cells = json::array();
    for (uint32_t i : c.cells) cells.push_back({i >> 14, (i >> 7) & 127, i & 127});
    list.push_back({{"label", labels[c.label]}, {"cells", cells}});
  }
  j["corrections"] = list;
  return j;
}

namespace {
const json& field(const json& obj, const char* key, const std::string& path) {
  if (!obj.is_object() || !obj.contains(key)) throw InputError(path + "." + key + ": missing");
  return obj.at(key);
}
double number(const json& v, const std::string& path) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(path + ": expected a finite number");
  return v.get<double>();
}
// An integer in [lo, hi] written as a JSON integer (1.5, 1e300 and 2^64 are refused, never wrapped).
uint64_t integer(const json& v, uint64_t lo, uint64_t hi, const std::string& path) {
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
    throw InputError(path + ": expected an integer " + std::to_string(lo) + ".." + std::to_string(hi));
  const uint64_t x = v.get<uint64_t>();
  if (x < lo || x > hi)
    throw InputError(path + ": " + std::to_string(x) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  return x;
}
bool boolean(const json& c, const char* key, bool fallback, const std::string& path) {
  if (!c.contains(key)) return fallback;
  if (!c[key].is_boolean()) throw InputError(path + "." + key + ": expected true or false");
  return c[key].get<bool>();
}
}  // namespace

ColorModelSet statsFromJson(const json& j, const std::string& source) {
  const std::string root = source + ": $";
  if (field(j, "format", root) != "chromaplan-color-stats")
    throw InputError(root + ".format: not chromaplan-color-stats");
  const json& version = field(j, "version", root);
  if (!(version.is_number_integer() && (version.get<int64_t>() == 1 || version.get<int64_t>() == 2)))
    throw InputError(root + ".version: " + version.dump() + " is not supported (this build reads versions 1 and 2)");
  ColorModelSet set;
  const std::string cs = field(j, "color_space", root).is_string() ? j["color_space"].get<std::string>() : "";
  if (cs.rfind("ycbcr-", 0) != 0)
    throw InputError(root + ".color_space: expected ycbcr-bt601-full or ycbcr-bt601-limited");
  try {
    set.convention = parseConvention(cs.substr(6));
  } catch (const InputError& e) {
    throw InputError(root + ".color_space: " + e.what());
  }
  set.params.unknownBound = number(field(j, "unknown_bound", root), root + ".unknown_bound");
  set.params.varianceFloor = number(field(j, "variance_floor", root), root + ".variance_floor");
  if (!(set.params.varianceFloor > 0)) throw InputError(root + ".variance_floor: must be positive");
  if (j.contains("luma_variance_floor")) {
    set.params.lumaVarianceFloor = number(j["luma_variance_floor"], root + ".luma_variance_floor");
    if (!(set.params.lumaVarianceFloor >= 0)) throw InputError(root + ".luma_variance_floor: must be non-negative");
  }
  if (j.contains("intensity_spread")) {
    set.params.intensitySpread = number(j["intensity_spread"], root + ".intensity_spread");
    if (!(set.params.intensitySpread >= 0)) throw InputError(root + ".intensity_spread: must be non-negative");
  }
  const json& colors = field(j, "colors", root);
  if (!colors.is_array()) throw InputError(root + ".colors: expected an array");
  if (colors.size() > static_cast<size_t>(kMaxColors))
    throw InputError(root + ".colors: " + std::to_string(colors.size()) + " colors (max 31)");
  // Colors may be listed in any order; each goes to its label, which must be 1..N, each once.
  std::vector<size_t> byLabel(colors.size() + 1, colors.size());
  for (size_t i = 0; i < colors.size(); ++i) {
    const std::string p = root + ".colors[" + std::to_string(i) + "]";
    const auto label = integer(field(colors[i], "label", p), 1, colors.size(), p + ".label");
    if (byLabel[label] != colors.size())
      throw InputError(p + ".label: " + std::to_string(label) + " is also the label of colors[" +
                       std::to_string(byLabel[label]) + "]");
    byLabel[label] = i;
  }
  for (size_t label = 1; label <= colors.size(); ++label) {
    const size_t i = byLabel[label];
    const std::string p = root + ".colors[" + std::to_string(i) + "]";
    const json& c = colors[i];
    const json& name = field(c, "name", p);
    if (!name.is_string()) throw InputError(p + ".name: expected a string");
    const json& disp = field(c, "display", p);
    if (!disp.is_array() || disp.size() != 3) throw InputError(p + ".display: expected [r,g,b]");
    uint8_t rgb[3];
    for (int ch = 0; ch < 3; ++ch) rgb[ch] = static_cast<uint8_t>(integer(disp[ch], 0, 255, p + ".display"));
    Label l;
    try {
      l = set.add(name.get<std::string>(), {rgb[0], rgb[1], rgb[2]});
    } catch (const InputError& e) {
      throw InputError(p + ".name: " + e.what());
    }
    ColorModel& m = set.at(l);
    m.enabled = boolean(c, "enabled", true, p);
    m.valid = boolean(c, "valid", true, p);
    const uint64_t count = integer(field(c, "count", p), 0, (uint64_t{1} << 63) - 1, p + ".count");
    std::array<double, 3> mean{}, var{};
    const json& jm = field(c, "mean", p);
    const json& jv = field(c, "variance", p);
    if (!jm.is_array() || jm.size() != 3 || !jv.is_array() || jv.size() != 3)
      throw InputError(p + ": mean and variance must be arrays of 3 numbers");
    for (int ch = 0; ch < 3; ++ch) {
      mean[ch] = number(jm[ch], p + ".mean");
      var[ch] = number(jv[ch], p + ".variance");
    }
    checkMoments(count, mean, var, p);
    m.stats = GaussStats::fromMoments(count, mean, var);
  }
  return set;
}

MapBundle mapFromJson(const json& j, const std::string& source) {
  const ColorModelSet set = statsFromJson(j, source);
  const std::string root = source + ": $";
  MapCorrections corrections;
  if (j.contains("corrections")) {
    if (j["version"] != 2) throw InputError(root + ".corrections: needs version 2");
    const json& list = j["corrections"];
    if (!list.is_array()) throw InputError(root + ".corrections: expected an array");
    for (size_t k = 0; k < list.size(); ++k) {
      const std::string p = root + ".corrections[" + std::to_string(k) + "]";
      MapCorrection c;
      c.label = static_cast<Label>(integer(field(list[k], "label", p), 0, set.size(), p + ".label"));
      const json& cells = field(list[k], "cells", p);
      if (!cells.is_array() || cells.empty()) throw InputError(p + ".cells: expected a non-empty array");
      for (size_t i = 0; i < cells.size(); ++i) {
        const std::string q = p + ".cells[" + std::to_string(i) + "]";
        if (!cells[i].is_array() || cells[i].size() != 3) throw InputError(q + ": expected [iy, icb, icr]");
        uint64_t ix[3];
        for (int ch = 0; ch < 3; ++ch) ix[ch] = integer(cells[i][ch], 0, ColorMap::kSide - 1, q);
        c.cells.push_back(static_cast<uint32_t>(
            ColorMap::cellIndex(static_cast<int>(ix[0]), static_cast<int>(ix[1]), static_cast<int>(ix[2]))));
      }
      normalize(c);
      corrections.push_back(std::move(c));
    }
  }
  return bundleFromSet(set, corrections);
}

ColorFormat jsonStatsFormat() {
  ColorFormat f;
  f.name = "json";
  f.runFile = "colors.json";
  f.summary =
      "color statistics (names, display colors, count, mean, variance) and map corrections; import rebuilds the map";
  f.exportOptions = {{"include-unlearnt", "", "also write colors never learnt (count 0)"}};
  f.encode = [](const MapBundle& b, const FormatOptions& o) {
    const bool all = optionFlag(o, "include-unlearnt");
    Encoded e;
    std::string left;
    const std::vector<int> labels = writtenLabels(b.set, all, b.corrections);
    for (size_t k = 1; k <= b.set.size(); ++k) {
      const ColorModel& c = b.set.at(static_cast<Label>(k));
      if (labels[k] == kLeftOut) {
        left += (left.empty() ? "" : ", ") + c.name;
      } else if (!left.empty()) {
        e.notes.push_back("labels from '" + c.name +
                          "' on are renumbered: never-learnt colors before it are left out "
                          "(--include-unlearnt keeps them)");
        break;
      }
    }
    if (!left.empty()) e.notes.insert(e.notes.begin(), "never learnt, left out: " + left);
    // Maps from learn-regions' other models (full covariance, mixtures,
    // histograms, priors) are not the Gaussians' rebuild: say what is lost.
    if (bundleFromSet(b.set, b.corrections).map != b.map)
      e.notes.push_back(
          "the map's table is not the rebuild of these Gaussians (other color models or priors); "
          "the JSON keeps only the statistics, so import rebuilds a different table (.cpmap keeps it)");
    const std::string text = mapToJson(b, all).dump(2) + "\n";
    e.bytes.assign(text.begin(), text.end());
    return e;
  };
  f.decode = [](const std::vector<uint8_t>& bytes, const std::string& source, const FormatOptions&) {
    json j;
    try {
      j = json::parse(bytes.begin(), bytes.end());
    } catch (const json::exception& e) {
      throw InputError(source + ": invalid JSON: " + e.what());
    }
    return Decoded{mapFromJson(j, source), {}};
  };
  return f;
}

}  // namespace cp::color
