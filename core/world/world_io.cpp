#include "chromaplan/world/world_io.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/util/read_file.hpp"
#include "chromaplan/world/illumination_schedule.hpp"

namespace cp {

using nlohmann::json;

namespace {

double deg2rad(double d) {
  return d * kPi / 180.0;
}
double rad2deg(double r) {
  return r * 180.0 / kPi;
}

// Reads JSON values and reports errors as "<file>: <json path>: expected ...".
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(source_ + ": " + path + ": " + what);
  }

  const json& member(const json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object()) fail(path, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(path, std::string("missing required field '") + key + "'");
    return *it;
  }
  bool hasMember(const json& obj, const char* key) const { return obj.is_object() && obj.contains(key); }

  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number, got " + typeName(v));
    double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "expected a finite number");
    return d;
  }
  double positive(const json& v, const std::string& path) const {
    double d = number(v, path);
    if (!(d > 0)) fail(path, "expected a positive size, got " + fmt(d));
    return d;
  }
  double nonNegative(const json& v, const std::string& path) const {
    double d = number(v, path);
    if (d < 0) fail(path, "expected a non-negative number, got " + fmt(d));
    return d;
  }
  // Angles are stored in radians; past this bound the way back (x 180/pi) may overflow to inf.
  double radians(double degrees, const std::string& path) const {
    if (std::fabs(degrees) > 1e6) fail(path, "expected an angle within +-1e6 degrees, got " + fmt(degrees));
    return deg2rad(degrees);
  }
  double numberOr(const json& obj, const std::string& path, const char* key, double fallback) const {
    return hasMember(obj, key) ? number(obj.at(key), path + "." + key) : fallback;
  }
  // `d` must lie in [lo, hi]; `what` names the quantity in the message.
  double within(double d, const std::string& path, double lo, double hi, const char* what) const {
    if (d < lo || d > hi)
      fail(path, std::string("expected ") + what + " from " + fmt(lo) + " to " + fmt(hi) + ", got " + fmt(d));
    return d;
  }
  double angleDeg(const json& obj, const std::string& path, const char* key) const {
    const double a = numberOr(obj, path, key, 0);
    return within(a, path + "." + key, -WorldLimits::maxAngleDeg, WorldLimits::maxAngleDeg, "an angle in degrees");
  }
  double coordinate(const json& v, const std::string& path) const {
    return within(number(v, path), path, -WorldLimits::maxCoordinate, WorldLimits::maxCoordinate, "a coordinate (m)");
  }
  void maxCount(const json& arr, const std::string& path, size_t limit, const char* what) const {
    if (arr.size() > limit)
      fail(path, std::to_string(arr.size()) + " " + what + ", more than the limit of " + std::to_string(limit));
  }
  std::string string(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "expected a string, got " + typeName(v));
    return v.get<std::string>();
  }
  bool boolean(const json& v, const std::string& path) const {
    if (!v.is_boolean()) fail(path, "expected true or false, got " + typeName(v));
    return v.get<bool>();
  }
  const json& array(const json& v, const std::string& path) const {
    if (!v.is_array()) fail(path, "expected an array, got " + typeName(v));
    return v;
  }
  Eigen::Vector3d vec3(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 3) fail(path, "expected an array of 3 numbers");
    return {number(v[0], path + "[0]"), number(v[1], path + "[1]"), number(v[2], path + "[2]")};
  }
  Eigen::Vector3d position(const json& v, const std::string& path) const {
    Eigen::Vector3d p = vec3(v, path);
    for (int k = 0; k < 3; ++k) coordinate(v[k], path + "[" + std::to_string(k) + "]");
    return p;
  }
  Eigen::Vector2d vec2(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 2) fail(path, "expected an array of 2 numbers");
    return {number(v[0], path + "[0]"), number(v[1], path + "[1]")};
  }

  // A typo such as "yaw" for "yaw_deg" must not silently fall back to a default.
  void allowOnly(const json& obj, const std::string& path, std::initializer_list<const char*> keys) const {
    if (!obj.is_object()) return;
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool ok = false;
      for (const char* k : keys) ok |= it.key() == k;
      if (!ok) {
        std::string known;
        for (const char* k : keys) known += (known.empty() ? "" : ", ") + std::string(k);
        fail(path, "unknown field '" + it.key() + "' (expected one of: " + known + ")");
      }
    }
  }

  static std::string typeName(const json& v) { return v.type_name(); }
  static std::string fmt(double d) {
    std::ostringstream ss;
    ss << d;
    return ss.str();
  }

 private:
  std::string source_;
};

Illumination parseIllumination(const Reader& rd, const json& j, const std::string& path) {
  Illumination il;
  rd.allowOnly(j, path, {"name", "ambient", "ambient_temperature_k", "intensity", "gradient", "lights"});
  il.name = rd.string(rd.member(j, path, "name"), path + ".name");
  il.ambient = rd.hasMember(j, "ambient") ? rd.nonNegative(j["ambient"], path + ".ambient") : il.ambient;
  rd.within(il.ambient, path + ".ambient", 0, WorldLimits::maxLightLevel, "a light level");
  il.ambientTemperature = rd.numberOr(j, path, "ambient_temperature_k", il.ambientTemperature);
  il.intensity = rd.hasMember(j, "intensity") ? rd.positive(j["intensity"], path + ".intensity") : il.intensity;
  rd.within(il.intensity, path + ".intensity", 0, WorldLimits::maxLightLevel, "a light level");
  if (rd.hasMember(j, "gradient")) il.gradient = rd.vec2(j["gradient"], path + ".gradient");
  for (int k = 0; k < 2; ++k)
    rd.within(il.gradient[k], path + ".gradient[" + std::to_string(k) + "]", -WorldLimits::maxGradient,
              WorldLimits::maxGradient, "a gradient (per m)");
  if (il.ambientTemperature < 1000 || il.ambientTemperature > 20000)
    rd.fail(path + ".ambient_temperature_k", "expected a colour temperature between 1000 and 20000 K");
  if (rd.hasMember(j, "lights")) {
    const json& ls = rd.array(j["lights"], path + ".lights");
    rd.maxCount(ls, path + ".lights", WorldLimits::maxLights, "lights");
    for (size_t i = 0; i < ls.size(); ++i) {
      const std::string lp = path + ".lights[" + std::to_string(i) + "]";
      Light l;
      rd.allowOnly(ls[i], lp, {"position", "intensity", "temperature_k"});
      l.position = rd.position(rd.member(ls[i], lp, "position"), lp + ".position");
      l.intensity = rd.hasMember(ls[i], "intensity") ? rd.nonNegative(ls[i]["intensity"], lp + ".intensity") : 1.0;
      rd.within(l.intensity, lp + ".intensity", 0, WorldLimits::maxLightLevel, "a light level");
      l.colorTemperature = rd.numberOr(ls[i], lp, "temperature_k", 5000);
      if (l.colorTemperature < 1000 || l.colorTemperature > 20000)
        rd.fail(lp + ".temperature_k", "expected a colour temperature between 1000 and 20000 K");
      il.lights.push_back(l);
    }
  }
  return il;
}

}  // namespace

World parseWorld(const std::string& text, const std::string& source) {
  Reader rd(source);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(source + ": malformed JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const json::exception& e) {
    // e.g. a number literal that overflows a double (the nearest JSON has to NaN/inf).
    throw InputError(source + ": malformed JSON: " + e.what());
  }
  if (!j.is_object()) rd.fail("$", "expected a JSON object at the top level");
  if (rd.hasMember(j, "format") && rd.string(j["format"], "$.format") != "chromaplan-world")
    rd.fail("$.format", "expected \"chromaplan-world\"");
  if (rd.hasMember(j, "version")) {
    // The JSON text of the value, not a rounded print: 1.0000000001 must not read as "1".
    double v = rd.number(j["version"], "$.version");
    if (v != 1)
      rd.fail("$.version", "unsupported version " + j["version"].dump() + " (this build reads version 1, an integer)");
  }

  rd.allowOnly(j, "$",
               {"format", "version", "name", "description", "field", "colors", "learn", "start", "illumination",
                "illumination_schedule", "objects"});
  World w;
  w.name = rd.hasMember(j, "name") ? rd.string(j["name"], "$.name") : source;
  if (rd.hasMember(j, "description")) w.description = rd.string(j["description"], "$.description");

  if (rd.hasMember(j, "field")) {
    const json& f = j["field"];
    if (!f.is_object()) rd.fail("$.field", "expected an object");
    rd.allowOnly(f, "$.field", {"length", "width", "border", "wall_height"});
    if (f.contains("length")) w.field.length = rd.positive(f["length"], "$.field.length");
    if (f.contains("width")) w.field.width = rd.positive(f["width"], "$.field.width");
    if (f.contains("border")) w.field.border = rd.nonNegative(f["border"], "$.field.border");
    if (f.contains("wall_height")) w.field.wallHeight = rd.nonNegative(f["wall_height"], "$.field.wall_height");
    rd.within(w.field.length, "$.field.length", 0, WorldLimits::maxFieldSize, "a length (m)");
    rd.within(w.field.width, "$.field.width", 0, WorldLimits::maxFieldSize, "a width (m)");
    rd.within(w.field.border, "$.field.border", 0, WorldLimits::maxBorder, "a border (m)");
    rd.within(w.field.wallHeight, "$.field.wall_height", 0, WorldLimits::maxBorder, "a wall height (m)");
  }

  // Colors: the palette. Names are labels; objects refer to them by name.
  const json& cols = rd.array(rd.member(j, "$", "colors"), "$.colors");
  if (cols.empty()) rd.fail("$.colors", "expected at least one color");
  if (cols.size() > 31) rd.fail("$.colors", "at most 31 colors are supported (labels are 5-bit)");
  for (size_t i = 0; i < cols.size(); ++i) {
    const std::string p = "$.colors[" + std::to_string(i) + "]";
    ColorDef c;
    rd.allowOnly(cols[i], p, {"name", "reflectance", "display", "background"});
    c.name = rd.string(rd.member(cols[i], p, "name"), p + ".name");
    if (c.name.empty()) rd.fail(p + ".name", "expected a non-empty name");
    if (w.colorIndex(c.name) >= 0) rd.fail(p + ".name", "duplicate color name '" + c.name + "'");
    c.reflectance = rd.vec3(rd.member(cols[i], p, "reflectance"), p + ".reflectance");
    for (int k = 0; k < 3; ++k)
      if (c.reflectance[k] < 0 || c.reflectance[k] > 1)
        rd.fail(p + ".reflectance[" + std::to_string(k) + "]", "expected a reflectance in [0, 1]");
    if (rd.hasMember(cols[i], "display")) {
      Eigen::Vector3d d = rd.vec3(cols[i]["display"], p + ".display");
      for (int k = 0; k < 3; ++k) {
        if (d[k] < 0 || d[k] > 255 || d[k] != std::floor(d[k]))
          rd.fail(p + ".display[" + std::to_string(k) + "]", "expected an integer in [0, 255]");
        c.display[k] = static_cast<uint8_t>(d[k]);
      }
    } else {
      for (int k = 0; k < 3; ++k) c.display[k] = static_cast<uint8_t>(std::lround(255 * c.reflectance[k]));
    }
    if (rd.hasMember(cols[i], "background")) c.background = rd.boolean(cols[i]["background"], p + ".background");
    w.colors.push_back(c);
  }

  auto resolveColor = [&](const json& v, const std::string& p) {
    std::string n = rd.string(v, p);
    int idx = w.colorIndex(n);
    if (idx < 0) {
      std::string known;
      for (const auto& c : w.colors) known += (known.empty() ? "" : ", ") + c.name;
      rd.fail(p, "unknown color name '" + n + "' (colors: " + known + ")");
    }
    return std::make_pair(n, idx);
  };

  // Learning schedule.
  const json& learn = rd.member(j, "$", "learn");
  rd.allowOnly(learn, "$.learn", {"colors", "time_limit_s", "rotation_threshold_deg"});
  const json& lc = rd.array(rd.member(learn, "$.learn", "colors"), "$.learn.colors");
  if (lc.empty()) rd.fail("$.learn.colors", "expected at least one color to learn");
  double defaultLimit = 60;
  const json* limits = nullptr;
  if (rd.hasMember(learn, "time_limit_s")) {
    const json& tl = learn["time_limit_s"];
    if (tl.is_object()) {
      limits = &tl;
    } else {
      defaultLimit = rd.within(rd.positive(tl, "$.learn.time_limit_s"), "$.learn.time_limit_s", 0,
                               WorldLimits::maxTimeLimit, "a time limit (s)");
    }
  }
  for (size_t i = 0; i < lc.size(); ++i) {
    const std::string p = "$.learn.colors[" + std::to_string(i) + "]";
    auto [n, idx] = resolveColor(lc[i], p);
    if (w.colors[idx].background) rd.fail(p, "color '" + n + "' is a background color and cannot be learnt");
    for (const auto& prev : w.schedule.colors)
      if (prev == n) rd.fail(p, "color '" + n + "' is listed twice");
    double lim = defaultLimit;
    if (limits && limits->contains(n))
      lim = rd.within(rd.positive((*limits)[n], "$.learn.time_limit_s." + n), "$.learn.time_limit_s." + n, 0,
                      WorldLimits::maxTimeLimit, "a time limit (s)");
    w.schedule.colors.push_back(n);
    w.schedule.timeLimit.push_back(lim);
  }
  if (limits) {
    for (auto it = limits->begin(); it != limits->end(); ++it) {
      bool listed = false;
      for (const auto& c : w.schedule.colors) listed |= (c == it.key());
      if (!listed) rd.fail("$.learn.time_limit_s." + it.key(), "time limit for a color that is not in $.learn.colors");
    }
  }
  if (rd.hasMember(learn, "rotation_threshold_deg")) {
    rd.positive(learn["rotation_threshold_deg"], "$.learn.rotation_threshold_deg");
    w.schedule.rotationThreshold = deg2rad(rd.angleDeg(learn, "$.learn", "rotation_threshold_deg"));
  }

  // Start pose.
  const json& st = rd.member(j, "$", "start");
  rd.allowOnly(st, "$.start", {"x", "y", "theta_deg"});
  w.start.x = rd.number(rd.member(st, "$.start", "x"), "$.start.x");
  w.start.y = rd.number(rd.member(st, "$.start", "y"), "$.start.y");
  w.start.theta = deg2rad(rd.angleDeg(st, "$.start", "theta_deg"));
  const double hx = w.field.length / 2 + w.field.border, hy = w.field.width / 2 + w.field.border;
  if (std::abs(w.start.x) > hx || std::abs(w.start.y) > hy)
    rd.fail("$.start", "start pose (" + Reader::fmt(w.start.x) + ", " + Reader::fmt(w.start.y) +
                           ") is outside the carpet (|x| <= " + Reader::fmt(hx) + ", |y| <= " + Reader::fmt(hy) + ")");

  // Illumination presets.
  if (rd.hasMember(j, "illumination")) {
    const json& ils = rd.array(j["illumination"], "$.illumination");
    rd.maxCount(ils, "$.illumination", WorldLimits::maxIlluminations, "illumination presets");
    std::set<std::string> names;
    for (size_t i = 0; i < ils.size(); ++i) {
      const std::string p = "$.illumination[" + std::to_string(i) + "]";
      Illumination il = parseIllumination(rd, ils[i], p);
      if (!names.insert(il.name).second) rd.fail(p + ".name", "duplicate illumination name '" + il.name + "'");
      w.illuminations.push_back(il);
    }
  }
  if (w.illuminations.empty()) {
    Illumination il;
    il.lights.push_back(Light{});
    w.illuminations.push_back(il);
  }

  // Changes of light during a run, checked against the presets above.
  if (rd.hasMember(j, "illumination_schedule")) {
    const json& sch = rd.array(j["illumination_schedule"], "$.illumination_schedule");
    rd.maxCount(sch, "$.illumination_schedule", WorldLimits::maxIlluminations, "illumination changes");
    for (size_t i = 0; i < sch.size(); ++i) {
      const std::string p = "$.illumination_schedule[" + std::to_string(i) + "]";
      rd.allowOnly(sch[i], p, {"t", "preset", "ramp"});
      IlluminationChange c;
      c.t = rd.number(rd.member(sch[i], p, "t"), p + ".t");
      c.preset = rd.string(rd.member(sch[i], p, "preset"), p + ".preset");
      c.ramp = rd.numberOr(sch[i], p, "ramp", 0);
      w.illuminationSchedule.push_back(c);
    }
    if (const auto bad = checkIlluminationSchedule(w, w.illuminationSchedule))
      rd.fail("$.illumination_schedule[" + std::to_string(bad->index) + "]." + bad->field, bad->message);
  }

  // Objects.
  const json& objs = rd.array(rd.member(j, "$", "objects"), "$.objects");
  rd.maxCount(objs, "$.objects", WorldLimits::maxObjects, "objects");
  size_t regionCount = 0;
  std::set<std::string> ids;
  for (size_t i = 0; i < objs.size(); ++i) {
    const std::string p = "$.objects[" + std::to_string(i) + "]";
    WorldObject o;
    rd.allowOnly(objs[i], p, {"id", "kind", "pose", "regions"});
    o.id = rd.string(rd.member(objs[i], p, "id"), p + ".id");
    if (o.id.empty()) rd.fail(p + ".id", "expected a non-empty id");
    if (!ids.insert(o.id).second) rd.fail(p + ".id", "duplicate object id '" + o.id + "'");
    std::string kind = rd.string(rd.member(objs[i], p, "kind"), p + ".kind");
    auto k = objectKindFromString(kind);
    if (!k)
      rd.fail(p + ".kind", "unknown kind '" + kind +
                               "' (goal, beacon, line, border, carpet, ball, panel, furniture, clutter, other)");
    o.kind = *k;
    const json& pose = rd.member(objs[i], p, "pose");
    rd.allowOnly(pose, p + ".pose", {"x", "y", "yaw_deg"});
    o.pose.x = rd.number(rd.member(pose, p + ".pose", "x"), p + ".pose.x");
    o.pose.y = rd.number(rd.member(pose, p + ".pose", "y"), p + ".pose.y");
    o.pose.theta = deg2rad(rd.angleDeg(pose, p + ".pose", "yaw_deg"));
    rd.coordinate(pose["x"], p + ".pose.x");
    rd.coordinate(pose["y"], p + ".pose.y");
    // Clutter stands outside the walls by definition; everything else must be on the carpet.
    if (o.kind != ObjectKind::Clutter && (std::abs(o.pose.x) > hx + 1e-9 || std::abs(o.pose.y) > hy + 1e-9))
      rd.fail(p + ".pose", "object '" + o.id + "' at (" + Reader::fmt(o.pose.x) + ", " + Reader::fmt(o.pose.y) +
                               ") is outside the field (|x| <= " + Reader::fmt(hx) + ", |y| <= " + Reader::fmt(hy) +
                               ")");
    const json& regs = rd.array(rd.member(objs[i], p, "regions"), p + ".regions");
    if (regs.empty()) rd.fail(p + ".regions", "expected at least one region");
    regionCount += regs.size();
    if (regionCount > WorldLimits::maxRegions)
      rd.fail(p + ".regions",
              "more than the limit of " + std::to_string(WorldLimits::maxRegions) + " regions in all objects together");
    for (size_t r = 0; r < regs.size(); ++r) {
      const std::string rp = p + ".regions[" + std::to_string(r) + "]";
      RegionDef rg;
      rd.allowOnly(regs[r], rp, {"color", "offset", "yaw_deg", "tilt_deg", "width", "height", "billboard"});
      auto [n, idx] = resolveColor(rd.member(regs[r], rp, "color"), rp + ".color");
      rg.color = n;
      rg.colorIndex = idx;
      if (rd.hasMember(regs[r], "offset")) rg.offset = rd.position(regs[r]["offset"], rp + ".offset");
      rg.yaw = deg2rad(rd.angleDeg(regs[r], rp, "yaw_deg"));
      rg.tilt = deg2rad(rd.angleDeg(regs[r], rp, "tilt_deg"));
      rg.width = rd.positive(rd.member(regs[r], rp, "width"), rp + ".width");
      rg.height = rd.positive(rd.member(regs[r], rp, "height"), rp + ".height");
      rd.within(rg.width, rp + ".width", 0, WorldLimits::maxRegionSize, "a width (m)");
      rd.within(rg.height, rp + ".height", 0, WorldLimits::maxRegionSize, "a height (m)");
      if (rd.hasMember(regs[r], "billboard")) rg.billboard = rd.boolean(regs[r]["billboard"], rp + ".billboard");
      o.regions.push_back(rg);
    }
    w.objects.push_back(std::move(o));
  }
  return w;
}

World loadWorld(const std::string& path) {
  return parseWorld(readFileText(path), path);
}

std::string worldToJson(const World& w) {
  json j;
  j["format"] = "chromaplan-world";
  j["version"] = 1;
  j["name"] = w.name;
  if (!w.description.empty()) j["description"] = w.description;
  j["field"] = {{"length", w.field.length},
                {"width", w.field.width},
                {"border", w.field.border},
                {"wall_height", w.field.wallHeight}};
  json cols = json::array();
  for (const auto& c : w.colors) {
    json cj = {{"name", c.name},
               {"reflectance", {c.reflectance.x(), c.reflectance.y(), c.reflectance.z()}},
               {"display", {c.display[0], c.display[1], c.display[2]}}};
    if (c.background) cj["background"] = true;
    cols.push_back(cj);
  }
  j["colors"] = cols;
  json limits = json::object();
  for (size_t i = 0; i < w.schedule.colors.size(); ++i) limits[w.schedule.colors[i]] = w.schedule.timeLimit[i];
  j["learn"] = {{"colors", w.schedule.colors},
                {"time_limit_s", limits},
                {"rotation_threshold_deg", rad2deg(w.schedule.rotationThreshold)}};
  j["start"] = {{"x", w.start.x}, {"y", w.start.y}, {"theta_deg", rad2deg(w.start.theta)}};
  json ils = json::array();
  for (const auto& il : w.illuminations) {
    json lj = json::array();
    for (const auto& l : il.lights)
      lj.push_back({{"position", {l.position.x(), l.position.y(), l.position.z()}},
                    {"intensity", l.intensity},
                    {"temperature_k", l.colorTemperature}});
    ils.push_back({{"name", il.name},
                   {"ambient", il.ambient},
                   {"ambient_temperature_k", il.ambientTemperature},
                   {"intensity", il.intensity},
                   {"gradient", {il.gradient.x(), il.gradient.y()}},
                   {"lights", lj}});
  }
  j["illumination"] = ils;
  if (!w.illuminationSchedule.empty()) j["illumination_schedule"] = scheduleToJson(w.illuminationSchedule);
  json objs = json::array();
  for (const auto& o : w.objects) {
    json regs = json::array();
    for (const auto& r : o.regions) {
      json rj = {{"color", r.color},
                 {"offset", {r.offset.x(), r.offset.y(), r.offset.z()}},
                 {"width", r.width},
                 {"height", r.height}};
      if (r.yaw != 0) rj["yaw_deg"] = rad2deg(r.yaw);
      if (r.tilt != 0) rj["tilt_deg"] = rad2deg(r.tilt);
      if (r.billboard) rj["billboard"] = true;
      regs.push_back(rj);
    }
    objs.push_back({{"id", o.id},
                    {"kind", toString(o.kind)},
                    {"pose", {{"x", o.pose.x}, {"y", o.pose.y}, {"yaw_deg", rad2deg(o.pose.theta)}}},
                    {"regions", regs}});
  }
  j["objects"] = objs;
  return j.dump(2) + "\n";
}

void saveWorld(const World& w, const std::string& path) {
  writeFileAtomic(path, worldToJson(w));
}

}  // namespace cp
