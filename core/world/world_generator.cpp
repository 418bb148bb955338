#include "chromaplan/world/world_generator.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/hash.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/constraints.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp {

namespace {

using nlohmann::json;

// Distributions are computed from raw 64-bit draws, not std::uniform_*_distribution,
// whose algorithms differ between standard libraries: the same seed must give the
// same worlds everywhere.
class Draw {
 public:
  explicit Draw(uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  int integer(int lo, int hi) {  // inclusive; the modulo bias is below 2^-40 for these ranges
    return lo + static_cast<int>(rng_() % static_cast<uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform(0, 1) < p; }

 private:
  std::mt19937_64 rng_;
};

// Millimetres (and tenths of a degree) are all a world file needs; rounding keeps the text stable and short.
double mm(double v) {
  return std::round(v * 1000.0) / 1000.0;
}
double deg(double radians) {
  return std::round(radians * kRadToDeg * 10.0) / 10.0;
}

struct PaletteColor {
  const char* name;
  double r, g, b;
  int dr, dg, db;
  bool background;
};

// The bundled worlds' palette (scripts/make_worlds.py); shades are jittered per world.
constexpr PaletteColor kPalette[] = {
    {"white", 0.82, 0.82, 0.80, 255, 255, 255, false}, {"green", 0.10, 0.36, 0.12, 0, 150, 0, false},
    {"yellow", 0.80, 0.68, 0.08, 255, 220, 0, false},  {"blue", 0.06, 0.22, 0.62, 0, 80, 255, false},
    {"pink", 0.88, 0.30, 0.50, 255, 105, 180, false},  {"orange_poster", 0.85, 0.42, 0.10, 255, 140, 0, true},
    {"denim", 0.12, 0.18, 0.38, 40, 60, 110, true},    {"beige", 0.66, 0.58, 0.46, 200, 180, 150, true},
    {"dark_grey", 0.12, 0.12, 0.13, 40, 40, 40, true}, {"red_bag", 0.62, 0.08, 0.10, 170, 20, 30, true},
};
constexpr PaletteColor kBallColor = {"orange", 0.90, 0.36, 0.05, 255, 120, 0, false};
constexpr const char* kBackground[] = {"orange_poster", "denim", "beige", "dark_grey", "red_bag"};

struct Preset {
  const char* name;
  double ambient, intensity, temperature;
};
constexpr Preset kPresets[] = {{"lab", 0.55, 1.0, 5000},
                               {"bright_lab", 0.65, 1.25, 5500},
                               {"dim", 0.35, 0.55, 4500},
                               {"warm_venue", 0.45, 0.9, 3200},
                               {"gradient", 0.5, 1.0, 5000}};

json colorJson(const PaletteColor& c, Draw* jitter) {
  auto shade = [&](double v) { return mm(std::min(0.95, v * (jitter ? jitter->uniform(0.92, 1.08) : 1.0))); };
  json j = {{"name", c.name}, {"reflectance", {shade(c.r), shade(c.g), shade(c.b)}}, {"display", {c.dr, c.dg, c.db}}};
  if (c.background) j["background"] = true;
  return j;
}

json region(const std::string& color, double x, double y, double z, double width, double height, double yawDeg = 0,
            double tiltDeg = 0, bool billboard = false) {
  json r = {{"color", color},     {"offset", {mm(x), mm(y), mm(z)}},
            {"yaw_deg", yawDeg},  {"tilt_deg", tiltDeg},
            {"width", mm(width)}, {"height", mm(height)}};
  if (billboard) r["billboard"] = true;
  return r;
}

json object(const std::string& id, const std::string& kind, double x, double y, double yaw, json regions) {
  return {{"id", id},
          {"kind", kind},
          {"pose", {{"x", mm(x)}, {"y", mm(y)}, {"yaw_deg", deg(yaw)}}},
          {"regions", std::move(regions)}};
}

// Carpet, lines (the bundled layout scaled with the field) and the four walls.
void addField(json& objects, double L, double W, double border, double wallH) {
  const double hx = L / 2, hy = W / 2, s = L / 4.4, lw = 0.025, lz = 0.002;
  objects.push_back(object("carpet", "carpet", 0, 0, 0,
                           json::array({region("green", 0, 0, 0, W + 2 * border, L + 2 * border, 0, 90)})));
  json lines = json::array();
  auto flat = [&](double x, double y, double across, double along, double yawDeg = 0) {
    lines.push_back(region("white", x, y, lz, across, along, yawDeg, 90));
  };
  flat(0, hy, lw, L);
  flat(0, -hy, lw, L);
  flat(hx, 0, W, lw);
  flat(-hx, 0, W, lw);
  flat(0, 0, W, lw);
  const double boxDepth = 0.65 * s, boxHalf = std::min(0.65 * s, 0.4 * W);
  for (double side : {1.0, -1.0}) {
    flat(side * (hx - boxDepth), 0, 2 * boxHalf, lw);
    flat(side * (hx - boxDepth / 2), boxHalf, lw, boxDepth);
    flat(side * (hx - boxDepth / 2), -boxHalf, lw, boxDepth);
  }
  const double r = 0.3 * s;
  const int chords = 12;
  for (int k = 0; k < chords; ++k) {
    const double a = 2 * kPi * (k + 0.5) / chords, chord = 2 * r * std::sin(kPi / chords);
    flat(r * std::cos(a), r * std::sin(a), chord + lw, lw, deg(a));
  }
  objects.push_back(object("field_lines", "line", 0, 0, 0, std::move(lines)));
  const double wx = hx + border, wy = hy + border;
  const struct {
    const char* id;
    double x, y, yaw, width;
  } walls[] = {{"wall_east", wx, 0, kPi, 2 * wy},
               {"wall_west", -wx, 0, 0, 2 * wy},
               {"wall_north", 0, wy, -kPi / 2, 2 * wx},
               {"wall_south", 0, -wy, kPi / 2, 2 * wx}};
  for (const auto& w : walls)
    objects.push_back(
        object(w.id, "border", w.x, w.y, w.yaw, json::array({region("white", 0, 0, wallH / 2, w.width, wallH)})));
}

json goal(const std::string& color, double x, double y, double yaw, double width, double height) {
  const double depth = 0.3;
  return object("goal_" + color, "goal", x, y, yaw,
                json::array({region(color, -depth / 2, 0, height / 2, width, height),
                             region(color, 0, width / 2, height / 2, depth, height, -90),
                             region(color, 0, -width / 2, height / 2, depth, height, 90)}));
}

json beacon(const std::string& id, const std::string& top, const std::string& bottom, double x, double y) {
  return object(
      id, "beacon", x, y, 0,
      json::array({region("white", 0, 0, 0.10, 0.1, 0.2, 0, 0, true), region(bottom, 0, 0, 0.25, 0.1, 0.1, 0, 0, true),
                   region(top, 0, 0, 0.35, 0.1, 0.1, 0, 0, true)}));
}

json illumination(const Preset& p, const std::string& name, double L, double W, Draw* d) {
  json lights = json::array();
  const double lx = 0.27 * L, ly = 0.28 * W;
  const bool warm = std::string(p.name) == "warm_venue";
  const double warmIntensity[4] = {0.85, 0.25, 0.6, 0.15};
  int k = 0;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const double jx = d ? d->uniform(-0.4, 0.4) : 0, jy = d ? d->uniform(-0.4, 0.4) : 0;
      const double z = d ? d->uniform(2.2, 3.0) : 2.6;
      const double intensity = warm ? warmIntensity[k] : (d ? d->uniform(0.3, 0.6) : 0.45);
      lights.push_back({{"position", {mm(sx * lx + jx), mm(sy * ly + jy), mm(z)}},
                        {"intensity", mm(intensity)},
                        {"temperature_k", warm ? 2900.0 : p.temperature}});
      ++k;
    }
  double gx = std::string(p.name) == "gradient" ? 0.14 : 0, gy = std::string(p.name) == "gradient" ? 0.05 : 0;
  double temperature = p.temperature, intensity = p.intensity;
  if (d) {
    if (d->chance(0.5)) gx = d->uniform(-0.15, 0.15), gy = d->uniform(-0.15, 0.15);
    temperature = std::round(d->uniform(0.8, 1.2) * p.temperature);
    intensity = p.intensity * d->uniform(0.85, 1.15);
  }
  return {{"name", name},
          {"ambient", p.ambient},
          {"ambient_temperature_k", temperature},
          {"intensity", mm(intensity)},
          {"gradient", {mm(gx), mm(gy)}},
          {"lights", std::move(lights)}};
}

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

// One draw from the distributions (docs/world-format.md). Returns the world file's JSON.
json drawWorld(Draw& d, uint64_t seed, int index, const WorldGeneratorOptions& opt) {
  const double L = mm(d.uniform(opt.minLength, opt.maxLength));
  const double W = mm(std::clamp(L * d.uniform(0.58, 0.72), opt.minWidth, opt.maxWidth));
  const double scale = L / 4.4, border = mm(std::min(0.7, 0.35 * scale)), wallH = 0.1;
  const double hx = L / 2, hy = W / 2, cx = hx + border, cy = hy + border;  // carpet half-sizes
  std::ostringstream what;
  what << "Generated world " << index << " of seed " << seed << ": field " << fixed(L, 2) << " x " << fixed(W, 2)
       << " m, border " << fixed(border, 2) << " m";

  json colors = json::array();
  for (const auto& c : kPalette) colors.push_back(colorJson(c, &d));
  json objects = json::array();
  addField(objects, L, W, border, wallH);

  // Goals: at the ends (the usual layout), on the sides, or in opposite corners.
  const double gw = mm(std::min(d.uniform(0.5, 1.2), 0.4 * W)), gh = mm(d.uniform(0.2, 0.4));
  const double layout = d.uniform(0, 1);
  const bool swapped = d.chance(0.5);
  const std::string plusGoal = swapped ? "blue" : "yellow", minusGoal = swapped ? "yellow" : "blue";
  if (layout < 0.6) {
    const double y1 = d.uniform(-0.2, 0.2) * hy, y2 = d.uniform(-0.2, 0.2) * hy;
    const double t1 = d.uniform(-15, 15) * kDegToRad, t2 = d.uniform(-15, 15) * kDegToRad;
    objects.push_back(goal(plusGoal, hx + 0.15, y1, kPi + t1, gw, gh));
    objects.push_back(goal(minusGoal, -hx - 0.15, y2, t2, gw, gh));
    what << "; goals at the ends";
  } else if (layout < 0.8) {
    const double x1 = d.uniform(0.2, 0.7) * hx, x2 = d.uniform(0.2, 0.7) * hx;
    objects.push_back(goal(plusGoal, x1, hy + 0.15, -kPi / 2, gw, gh));
    objects.push_back(goal(minusGoal, -x2, -hy - 0.15, kPi / 2, gw, gh));
    what << "; goals on the sides";
  } else {
    const double x = hx - 0.1, y = d.uniform(0.3, 0.8) * hy;
    const double a = std::atan2(-y, -x);
    objects.push_back(goal(plusGoal, x, y, a, gw, gh));
    objects.push_back(goal(minusGoal, -x, -y, a + kPi, gw, gh));
    what << "; goals in opposite corners";
  }
  what << " (" << fixed(gw, 2) << " x " << fixed(gh, 2) << " m, yellow at " << (swapped ? "-x" : "+x") << ")";

  // Beacons: pink over/under yellow or blue, placed anywhere on the carpet.
  const char* bands[4][2] = {{"pink", "yellow"}, {"yellow", "pink"}, {"pink", "blue"}, {"blue", "pink"}};
  int order[4] = {0, 1, 2, 3};
  for (int i = 3; i > 0; --i) std::swap(order[i], order[d.integer(0, i)]);
  const int beacons = d.integer(opt.minBeacons, opt.maxBeacons);
  for (int b = 0; b < beacons; ++b) {
    const auto& band = bands[b < 4 ? order[b] : d.integer(0, 3)];
    const double x = d.uniform(-cx + 0.15, cx - 0.15), y = d.uniform(-cy + 0.15, cy - 0.15);
    objects.push_back(beacon("beacon_" + std::to_string(b) + "_" + band[0] + "_" + band[1], band[0], band[1], x, y));
  }
  what << "; " << beacons << " beacons";

  // Optional ball: a sixth color to learn, small and lying on the field.
  const bool ball = d.chance(opt.ballProbability);
  if (ball) {
    colors.push_back(colorJson(kBallColor, &d));
    const double x = d.uniform(-hx + 0.2, hx - 0.2), y = d.uniform(-hy + 0.2, hy - 0.2);
    objects.push_back(
        object("ball", "ball", x, y, 0, json::array({region("orange", 0, 0, 0.04, 0.08, 0.08, 0, 0, true)})));
    what << "; a ball";
  }

  // Clutter beyond the walls, facing the field, in the background colors.
  const int clutter = d.integer(0, opt.maxClutter);
  for (int c = 0; c < clutter; ++c) {
    const int side = d.integer(0, 3);
    const double along = d.uniform(-1, 1), out = d.uniform(0.1, 1.0);
    double x, y, yaw;
    if (side < 2) {
      x = (side == 0 ? 1 : -1) * (cx + out), y = along * cy, yaw = side == 0 ? kPi : 0;
    } else {
      x = along * cx, y = (side == 2 ? 1 : -1) * (cy + out), yaw = side == 2 ? -kPi / 2 : kPi / 2;
    }
    const double w = d.uniform(0.3, 0.9), h = d.uniform(0.3, 0.9);
    const double z = d.chance(0.3) ? d.uniform(0.35, 1.0) : h / 2;
    const std::string color = kBackground[d.integer(0, 4)];
    objects.push_back(object("clutter_" + std::to_string(c), "clutter", x, y, yaw + d.uniform(-0.4, 0.4),
                             json::array({region(color, 0, 0, z, w, h)})));
  }
  what << "; " << clutter << " clutter panels";

  // Start: anywhere on the carpet at least 0.2 m from the walls (the ERS-7 body is 0.32 m long), any heading.
  const double sx = mm(d.uniform(-cx + 0.2, cx - 0.2)), sy = mm(d.uniform(-cy + 0.2, cy - 0.2));
  const double st = deg(d.uniform(-kPi, kPi));
  what << "; start (" << fixed(sx, 2) << ", " << fixed(sy, 2) << ", " << fixed(st, 0) << " deg)";

  // Illumination: a preset, re-drawn (intensity, color temperature, gradient, lamps), then the plain presets.
  const Preset& preset = kPresets[d.integer(0, 4)];
  json lights = json::array({illumination(preset, std::string("generated_") + preset.name, L, W, &d)});
  for (const auto& p : kPresets) lights.push_back(illumination(p, p.name, L, W, nullptr));
  what << "; light " << lights[0]["name"].get<std::string>() << " (gradient " << lights[0]["gradient"][0].get<double>()
       << ", " << lights[0]["gradient"][1].get<double>() << " /m, " << lights[0]["ambient_temperature_k"].get<double>()
       << " K)";

  // Time[Color] grows with the field: the walks do.
  const double stretch = std::max(1.0, scale);
  json limits = {{"white", std::round(40 * stretch)},
                 {"green", std::round(30 * stretch)},
                 {"yellow", std::round(40 * stretch)},
                 {"blue", std::round(40 * stretch)},
                 {"pink", std::round(40 * stretch)}};
  json learn = {"white", "green", "yellow", "blue", "pink"};
  if (ball) learn.push_back("orange"), limits["orange"] = std::round(40 * stretch);
  what << ".";

  return {
      {"format", "chromaplan-world"},
      {"version", 1},
      {"name", "gen_" + std::to_string(seed) + "_" + std::to_string(index)},
      {"description", what.str()},
      {"field", {{"length", L}, {"width", W}, {"border", border}, {"wall_height", wallH}}},
      {"colors", std::move(colors)},
      {"learn", {{"colors", std::move(learn)}, {"time_limit_s", std::move(limits)}, {"rotation_threshold_deg", 360}}},
      {"start", {{"x", sx}, {"y", sy}, {"theta_deg", st}}},
      {"illumination", std::move(lights)},
      {"objects", std::move(objects)}};
}

const char* ruleName(ConstraintViolation::Rule r) {
  switch (r) {
    case ConstraintViolation::Rule::MinDistance:
      return "600 mm rule";
    case ConstraintViolation::Rule::SameDimensionAngle:
      return "90-degree rule";
    case ConstraintViolation::Rule::Placement:
      return "start placement";
  }
  return "constraint";
}

}  // namespace

void checkGeneratorOptions(const WorldGeneratorOptions& opt) {
  auto fail = [](const std::string& m) { throw InputError("worlds generate: " + m); };
  if (!(opt.minLength >= 2 && opt.minLength <= opt.maxLength && opt.maxLength <= 100))
    fail("field length range must satisfy 2 <= min <= max <= 100 m");
  if (!(opt.minWidth >= 2 && opt.minWidth <= opt.maxWidth && opt.maxWidth <= 100))
    fail("field width range must satisfy 2 <= min <= max <= 100 m");
  if (opt.minBeacons < 1 || opt.minBeacons > opt.maxBeacons || opt.maxBeacons > 20)
    fail("beacon count range must satisfy 1 <= min <= max <= 20 (pink is only on beacons)");
  if (opt.maxClutter < 0 || opt.maxClutter > 100) fail("clutter count must be in 0..100");
  if (!(opt.ballProbability >= 0 && opt.ballProbability <= 1)) fail("ball probability must be in 0..1");
  if (opt.maxDraws < 1) fail("max draws must be at least 1");
}

GeneratedWorld generateWorld(uint64_t seed, int index, const WorldGeneratorOptions& opt) {
  checkGeneratorOptions(opt);
  Draw d(splitmix64(splitmix64(seed) ^ static_cast<uint64_t>(index)));
  std::map<std::string, int> why;
  for (int draw = 1; draw <= opt.maxDraws; ++draw) {
    const std::string text = drawWorld(d, seed, index, opt).dump(2) + "\n";
    GeneratedWorld g;
    try {
      g.world = parseWorld(text, "generated world " + std::to_string(index));
    } catch (const InputError& e) {
      ++why["rejected by the loader: " + std::string(e.what())];
      continue;
    }
    const auto violations = checkConstraints(g.world);
    if (!violations.empty()) {
      ++why[ruleName(violations.front().rule)];
      continue;
    }
    g.json = text;
    g.draws = draw;
    return g;
  }
  std::ostringstream m;
  m << "impossible distribution: world " << index << " of seed " << seed << ": all " << opt.maxDraws
    << " draws were illegal (";
  bool first = true;
  for (const auto& [reason, n] : why) m << (first ? "" : "; ") << n << " x " << reason, first = false;
  m << ")";
  throw InputError(m.str());
}

}  // namespace cp
