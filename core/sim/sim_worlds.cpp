#include "chromaplan/sim/sim_worlds.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chromaplan/util/hash.hpp"
#include "chromaplan/util/math.hpp"

namespace cp::sim {

int addColor(World& w, const std::string& name, const Eigen::Vector3d& refl, bool background) {
  ColorDef c;
  c.name = name;
  c.reflectance = refl;
  c.background = background;
  w.colors.push_back(c);
  return static_cast<int>(w.colors.size()) - 1;
}

int addRegionObject(World& w, ObjectKind kind, const std::string& id, const std::string& color, const Pose2& pose,
                    const Eigen::Vector3d& offset, double width, double height, double tilt, double yaw,
                    bool billboard) {
  WorldObject o;
  o.id = id;
  o.kind = kind;
  o.pose = pose;
  RegionDef r;
  r.color = color;
  r.colorIndex = w.colorIndex(color);
  r.offset = offset;
  r.width = width;
  r.height = height;
  r.tilt = tilt;
  r.yaw = yaw;
  r.billboard = billboard;
  o.regions.push_back(r);
  w.objects.push_back(o);
  return static_cast<int>(w.objects.size()) - 1;
}

World makeSoccerWorld() {
  World w;
  w.name = "sim_soccer";
  addColor(w, "white", {0.82, 0.82, 0.80});
  addColor(w, "green", {0.10, 0.36, 0.12});
  addColor(w, "yellow", {0.80, 0.68, 0.08});
  addColor(w, "blue", {0.06, 0.22, 0.62});
  addColor(w, "pink", {0.88, 0.30, 0.50});
  addColor(w, "orange_poster", {0.85, 0.42, 0.10}, true);
  addColor(w, "denim", {0.12, 0.18, 0.38}, true);
  addColor(w, "beige", {0.66, 0.58, 0.46}, true);
  const double L = 4.4, Wd = 2.9, B = 0.35, lw = 0.025, lz = 0.002;
  const double flat = kPi / 2;
  addRegionObject(w, ObjectKind::Carpet, "carpet", "green", {}, {0, 0, 0}, Wd + 2 * B, L + 2 * B, flat);
  // 12 line segments: sides (2 halves each), ends, halfway, penalty boxes.
  auto line = [&](double x, double y, double len, bool alongX) {
    addRegionObject(w, ObjectKind::Line, "line" + std::to_string(w.objects.size()), "white", {}, {x, y, lz},
                    alongX ? lw : len, alongX ? len : lw, flat, 0);
  };
  // Regions with yaw 0, tilt 90: width spans y, height spans x.
  line(-L / 4, Wd / 2, L / 2, true);
  line(L / 4, Wd / 2, L / 2, true);
  line(-L / 4, -Wd / 2, L / 2, true);
  line(L / 4, -Wd / 2, L / 2, true);
  line(L / 2, 0, Wd, false);
  line(-L / 2, 0, Wd, false);
  line(0, 0, Wd, false);
  line(L / 2 - 0.65, 0, 1.3, false);
  line(-L / 2 + 0.65, 0, 1.3, false);
  line(L / 2 - 0.325, 0.65, 0.65, true);
  line(L / 2 - 0.325, -0.65, 0.65, true);
  line(-L / 2 + 0.325, 0.65, 0.65, true);
  // Walls.
  const double wx = L / 2 + B, wy = Wd / 2 + B;
  addRegionObject(w, ObjectKind::Border, "wall_e", "white", {wx, 0, kPi}, {0, 0, 0.05}, 2 * wy, 0.1);
  addRegionObject(w, ObjectKind::Border, "wall_w", "white", {-wx, 0, 0}, {0, 0, 0.05}, 2 * wy, 0.1);
  addRegionObject(w, ObjectKind::Border, "wall_n", "white", {0, wy, -kPi / 2}, {0, 0, 0.05}, 2 * wx, 0.1);
  addRegionObject(w, ObjectKind::Border, "wall_s", "white", {0, -wy, kPi / 2}, {0, 0, 0.05}, 2 * wx, 0.1);
  // Goals: back panel + 2 side panels.
  for (int g = 0; g < 2; ++g) {
    const double sgn = g == 0 ? 1 : -1;
    const std::string col = g == 0 ? "yellow" : "blue";
    WorldObject o;
    o.id = "goal_" + col;
    o.kind = ObjectKind::Goal;
    o.pose = {sgn * (L / 2 + 0.15), 0, g == 0 ? kPi : 0};
    RegionDef back, s1, s2;
    back.color = s1.color = s2.color = col;
    back.colorIndex = s1.colorIndex = s2.colorIndex = w.colorIndex(col);
    back.offset = {-0.15, 0, 0.15};
    back.width = 0.8;
    back.height = 0.3;
    s1.offset = {0, 0.4, 0.15};
    s1.yaw = -kPi / 2;
    s1.width = s1.height = 0.3;
    s2.offset = {0, -0.4, 0.15};
    s2.yaw = kPi / 2;
    s2.width = s2.height = 0.3;
    o.regions = {back, s1, s2};
    w.objects.push_back(o);
  }
  // Beacons: white base band + two colour bands, billboards.
  const char* tops[4][2] = {{"pink", "yellow"}, {"yellow", "pink"}, {"pink", "blue"}, {"blue", "pink"}};
  const double bx[4] = {1.1, 1.1, -1.1, -1.1}, by[4] = {1.65, -1.65, 1.65, -1.65};
  for (int b = 0; b < 4; ++b) {
    WorldObject o;
    o.id = "beacon" + std::to_string(b);
    o.kind = ObjectKind::Beacon;
    o.pose = {bx[b], by[b], 0};
    RegionDef r0, r1, r2;
    r0.color = "white";
    r1.color = tops[b][1];
    r2.color = tops[b][0];
    r0.offset = {0, 0, 0.1};
    r0.height = 0.2;
    r1.offset = {0, 0, 0.25};
    r2.offset = {0, 0, 0.35};
    for (RegionDef* r : {&r0, &r1, &r2}) {
      r->colorIndex = w.colorIndex(r->color);
      r->width = 0.1;
      r->billboard = true;
    }
    o.regions = {r0, r1, r2};
    w.objects.push_back(o);
  }
  // Clutter outside the field.
  addRegionObject(w, ObjectKind::Clutter, "poster", "orange_poster", {3.2, 1.2, 200 * kPi / 180}, {0, 0, 0.6}, 0.6,
                  0.5);
  addRegionObject(w, ObjectKind::Clutter, "jeans", "denim", {-3.1, -0.8, 0}, {0, 0, 0.4}, 0.5, 0.8);
  addRegionObject(w, ObjectKind::Clutter, "box", "beige", {0.5, 2.6, -kPi / 2}, {0, 0, 0.3}, 0.7, 0.6);
  addRegionObject(w, ObjectKind::Clutter, "box2", "beige", {-1.5, -2.7, kPi / 2}, {0, 0, 0.25}, 0.5, 0.5);
  addRegionObject(w, ObjectKind::Clutter, "bag", "denim", {2.0, -2.8, kPi / 2}, {0, 0, 0.35}, 0.4, 0.5);
  addRegionObject(w, ObjectKind::Clutter, "poster2", "orange_poster", {-3.3, 1.5, 0}, {0, 0, 1.0}, 0.8, 0.6);
  Illumination il;
  il.name = "lab";
  for (double x : {-1.2, 1.2})
    for (double y : {-0.8, 0.8}) {
      Light l;
      l.position = {x, y, 2.6};
      l.intensity = 0.45;
      il.lights.push_back(l);
    }
  w.illuminations.push_back(il);
  return w;
}

World makeCrowdedWorld(int landmarks, uint64_t seed, double spacing, bool mixed) {
  World w;
  w.name = "crowded_" + std::to_string(landmarks);
  addColor(w, "white", {0.82, 0.82, 0.80});
  addColor(w, "green", {0.10, 0.36, 0.12});
  addColor(w, "yellow", {0.80, 0.68, 0.08});
  addColor(w, "blue", {0.06, 0.22, 0.62});
  addColor(w, "pink", {0.88, 0.30, 0.50});
  const double side = std::max(1.0, spacing * std::sqrt(static_cast<double>(landmarks)));
  w.field.length = w.field.width = side;
  w.field.border = 0.3;
  w.start = Pose2{0, 0, 0};
  uint64_t counter = splitmix64(seed);
  auto uniform = [&](double lo, double hi) {  // counter-based, the same on every platform
    return lo + (hi - lo) * static_cast<double>(splitmix64(counter++) >> 11) * 0x1.0p-53;
  };
  const char* colors[] = {"yellow", "blue", "pink", "white"};
  for (int i = 0; i < landmarks; ++i) {
    const Pose2 pose{uniform(-side / 2, side / 2), uniform(-side / 2, side / 2), uniform(-kPi, kPi)};
    const std::string id = "lm" + std::to_string(i);
    const double kind = mixed ? uniform(0, 1) : 0;
    const std::string color = colors[static_cast<int>(uniform(0, 4)) % 4];
    if (kind < 0.5) {  // a two-band beacon: white pole, two bands
      const std::string other = color == "pink" ? "yellow" : "pink";
      const int o = addRegionObject(w, ObjectKind::Beacon, id, "white", pose, {0, 0, 0.1}, 0.1, 0.2, 0, 0, true);
      for (int band = 0; band < 2; ++band) {
        RegionDef r = w.objects[o].regions[0];
        r.color = band ? other : color;
        r.colorIndex = w.colorIndex(r.color);
        r.offset = {0, 0, 0.25 + 0.1 * band};
        r.height = 0.1;
        w.objects[o].regions.push_back(r);
      }
    } else if (kind < 0.8) {  // a single-color panel in one of three sizes
      const double width = 0.3 + 0.2 * static_cast<int>(uniform(0, 3));
      addRegionObject(w, ObjectKind::Panel, id, color, pose, {0, 0, 0.15}, width, 0.3);
    } else if (kind < 0.95) {  // a flat mat
      addRegionObject(w, ObjectKind::Other, id, color, pose, {0, 0, 0.001}, uniform(0.2, 0.8), uniform(0.2, 0.8),
                      kPi / 2);
    } else {  // a wide panel, spanning many grid cells
      addRegionObject(w, ObjectKind::Panel, id, color, pose, {0, 0, 0.3}, uniform(5, 20), 0.6);
    }
  }
  return w;
}

}  // namespace cp::sim
