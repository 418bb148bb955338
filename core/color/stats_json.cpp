#include "chromaplan/color/stats_json.hpp"

#include <cmath>

#include "chromaplan/util/errors.hpp"

namespace cp::color {

using nlohmann::json;

json statsToJson(const ColorModelSet& set) {
  json colors = json::array();
  for (size_t k = 1; k <= set.size(); ++k) {
    const ColorModel& c = set.at(static_cast<Label>(k));
    json mean = json::array(), var = json::array();
    for (int ch = 0; ch < 3; ++ch) {
      mean.push_back(c.stats.mean(ch));
      var.push_back(c.stats.variance(ch));
    }
    colors.push_back({{"label", k},
                      {"name", c.name},
                      {"display", {c.display.r, c.display.g, c.display.b}},
                      {"enabled", c.enabled},
                      {"valid", c.valid},
                      {"count", c.stats.count()},
                      {"mean", mean},
                      {"variance", var}});
  }
  return {{"format", "chromaplan-color-stats"},
          {"version", 1},
          {"color_space", "ycbcr-" + conventionName(set.convention)},
          {"channels", {"Y", "Cb", "Cr"}},
          {"unknown_bound", set.params.unknownBound},
          {"variance_floor", set.params.varianceFloor},
          {"luma_variance_floor", set.params.lumaVarianceFloor},
          {"colors", colors}};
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
bool flag(const json& obj, const char* key, const std::string& path) {
  if (!obj.contains(key)) return true;
  if (!obj.at(key).is_boolean()) throw InputError(path + "." + key + ": expected true or false");
  return obj.at(key).get<bool>();
}
}  // namespace

ColorModelSet statsFromJson(const json& j, const std::string& source) {
  const std::string root = source + ": $";
  if (field(j, "format", root) != "chromaplan-color-stats")
    throw InputError(root + ".format: not chromaplan-color-stats");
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
  const json& colors = field(j, "colors", root);
  if (!colors.is_array()) throw InputError(root + ".colors: expected an array");
  for (size_t i = 0; i < colors.size(); ++i) {
    const std::string p = root + ".colors[" + std::to_string(i) + "]";
    const json& c = colors[i];
    const json& name = field(c, "name", p);
    if (!name.is_string()) throw InputError(p + ".name: expected a string");
    const json& disp = field(c, "display", p);
    if (!disp.is_array() || disp.size() != 3) throw InputError(p + ".display: expected [r,g,b]");
    uint8_t rgb[3];
    for (int ch = 0; ch < 3; ++ch) {
      const double v = number(disp[ch], p + ".display");
      if (v < 0 || v > 255 || v != std::floor(v)) throw InputError(p + ".display: components must be integers 0..255");
      rgb[ch] = static_cast<uint8_t>(v);
    }
    Label l;
    try {
      l = set.add(name.get<std::string>(), {rgb[0], rgb[1], rgb[2]});
    } catch (const InputError& e) {
      throw InputError(p + ".name: " + e.what());
    }
    ColorModel& m = set.at(l);
    m.enabled = flag(c, "enabled", p);
    m.valid = flag(c, "valid", p);
    const double count = number(field(c, "count", p), p + ".count");
    if (count < 0 || count != std::floor(count) || count >= 0x1p64)
      throw InputError(p + ".count: expected a non-negative integer below 2^64");
    std::array<double, 3> mean{}, var{};
    const json& jm = field(c, "mean", p);
    const json& jv = field(c, "variance", p);
    if (!jm.is_array() || jm.size() != 3 || !jv.is_array() || jv.size() != 3)
      throw InputError(p + ": mean and variance must be arrays of 3 numbers");
    for (int ch = 0; ch < 3; ++ch) {
      mean[ch] = number(jm[ch], p + ".mean");
      var[ch] = number(jv[ch], p + ".variance");
      if (var[ch] < 0) throw InputError(p + ".variance: must be >= 0");
      // The set stores count * variance; it must stay finite to be written back.
      if (!std::isfinite(var[ch] * count)) throw InputError(p + ".variance: too large for the count");
    }
    m.stats = GaussStats::fromMoments(static_cast<uint64_t>(count), mean, var);
  }
  return set;
}

}  // namespace cp::color
