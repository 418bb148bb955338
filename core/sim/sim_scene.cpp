// Scene building and lighting: the world's regions and the room as convex polygons,
// each with a static grid of Lambertian irradiance (both sides) that the fast renderer
// interpolates; billboards get their grid per frame in setupFrame. See docs/simulator.md.
#include "chromaplan/sim/sim_scene.hpp"

#include <algorithm>
#include <atomic>

#include "chromaplan/util/math.hpp"

namespace cp {

namespace {

// Planck spectral radiance (arbitrary units) at wavelength `nm` for temperature `k`.
double planck(double nm, double k) {
  const double l = nm * 1e-9;
  const double c2 = 1.4387769e-2;  // m K
  return 1.0 / (l * l * l * l * l * (std::exp(c2 / (l * k)) - 1.0));
}

std::atomic<uint64_t> g_simulatorSerial{0};

}  // namespace

Eigen::Vector3d kelvinToRgb(double kelvin, double whitePoint) {
  const double nm[3] = {610, 550, 465};
  Eigen::Vector3d c;
  for (int i = 0; i < 3; ++i) c[i] = planck(nm[i], kelvin) / planck(nm[i], whitePoint);
  const double y = 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
  return c / y;
}

namespace sim::detail {

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

Scene buildScene(const World& world, const Illumination& light, const SimulatorConfig& cfg) {
  Scene m;
  m.serial = ++g_simulatorSerial;
  m.cell = std::max(0.02, cfg.lightCellSize);

  auto setRefl = [](Prim& p, const Eigen::Vector3d& r) {
    for (int c = 0; c < 3; ++c) p.refl[c] = static_cast<float>(std::max(0.0, r[c]));
  };

  // World regions.
  for (size_t oi = 0; oi < world.objects.size(); ++oi) {
    const WorldObject& o = world.objects[oi];
    if (o.kind == ObjectKind::Clutter && !cfg.clutter) continue;
    for (size_t ri = 0; ri < o.regions.size(); ++ri) {
      const PlacedRegion pr = world.place(static_cast<int>(oi), static_cast<int>(ri));
      if (pr.width <= 0 || pr.height <= 0) continue;
      Prim p;
      p.region = pr;
      p.billboard = pr.billboard;
      p.normal = pr.normal;
      const bool validColor = pr.colorIndex >= 0 && pr.colorIndex < static_cast<int>(world.colors.size());
      if (validColor) {
        const ColorDef& cd = world.colors[pr.colorIndex];
        setRefl(p, cd.reflectance);
        if (!cd.background && o.labelled() && pr.colorIndex < 255) p.label = static_cast<uint8_t>(pr.colorIndex + 1);
      }
      if (std::abs(pr.normal.z()) > 0.99)
        p.bias = 1.0f + 0.25f * static_cast<float>(std::clamp(pr.center.z(), -0.01, 0.02));
      const auto c = regionCorners(pr, pr.center + pr.normal);
      p.nv = 4;
      for (int k = 0; k < 4; ++k) p.v[k] = c[k];
      m.prims.push_back(p);
    }
  }
  // The room: floor beyond the carpet, a 24-sided wall prism and a ceiling.
  if (cfg.clutter) {
    const int n = 24;
    // The room is never smaller than what stands in it: its inradius (cos(pi/n) of R) keeps a
    // metre beyond the walls' corners and half a metre beyond every object, so a large field
    // (generated ones reach 9 x 6 m) does not have room walls standing on its carpet.
    double need =
        std::hypot(world.field.length / 2 + world.field.border, world.field.width / 2 + world.field.border) + 1.0;
    for (const WorldObject& o : world.objects) need = std::max(need, std::hypot(o.pose.x, o.pose.y) + 0.5);
    const double R = std::max(cfg.roomRadius, need / std::cos(kPi / n)), H = cfg.roomHeight;
    Prim floor, ceil;
    floor.nv = ceil.nv = n;
    floor.normal = ceil.normal = Eigen::Vector3d(0, 0, 1);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      floor.v[i] = Eigen::Vector3d(R * std::cos(a), R * std::sin(a), -0.003);
      ceil.v[i] = Eigen::Vector3d(R * std::cos(a), R * std::sin(a), H);
    }
    setRefl(floor, cfg.floorReflectance);
    setRefl(ceil, cfg.ceilingReflectance);
    m.prims.push_back(floor);
    m.prims.push_back(ceil);
    for (int i = 0; i < n; ++i) {
      const double a0 = 2 * kPi * i / n, a1 = 2 * kPi * (i + 1) / n;
      Prim wall;
      wall.nv = 4;
      wall.v[0] = Eigen::Vector3d(R * std::cos(a0), R * std::sin(a0), -0.01);
      wall.v[1] = Eigen::Vector3d(R * std::cos(a1), R * std::sin(a1), -0.01);
      wall.v[2] = Eigen::Vector3d(R * std::cos(a1), R * std::sin(a1), H + 0.01);
      wall.v[3] = Eigen::Vector3d(R * std::cos(a0), R * std::sin(a0), H + 0.01);
      wall.normal = (wall.v[1] - wall.v[0]).cross(wall.v[3] - wall.v[0]).normalized();
      setRefl(wall, cfg.roomReflectance);
      m.prims.push_back(wall);
    }
  }
  // Irradiance grids.
  m.billboardGridOffset.assign(m.prims.size(), -1);
  for (size_t i = 0; i < m.prims.size(); ++i) {
    Prim& p = m.prims[i];
    if (p.billboard) {
      p.gnu = 2;
      p.gnv = m.gridCount(p.region.height);
      m.billboardGridOffset[i] = static_cast<int>(m.bbGridFloats);
      m.bbGridFloats += static_cast<size_t>(3 * p.gnu * p.gnv);
      continue;
    }
    Scene::frameOf(p);
    p.gnu = m.gridCount(p.su);
    p.gnv = m.gridCount(p.sv);
    p.gridOffset = m.grids.size();
    m.grids.resize(m.grids.size() + 6 * static_cast<size_t>(p.gnu * p.gnv));
  }
  // One float of padding: evalE reads each node's three values as a 4-float vector.
  m.grids.push_back(0.0f);
  relight(m, light, light, 1.0, cfg);
  return m;
}

void relight(Scene& m, const Illumination& from, const Illumination& to, double weight, const SimulatorConfig& cfg) {
  auto term = [&](const Illumination& light, double w) {
    Scene::Term t;
    t.weight = w;
    t.ambient = light.ambient;
    t.intensity = light.intensity;
    t.ambientRgb = kelvinToRgb(light.ambientTemperature, cfg.whitePoint);
    for (const auto& l : light.lights)
      t.lights.push_back({l.position, kelvinToRgb(l.colorTemperature, cfg.whitePoint) * l.intensity});
    t.gradient = light.gradient;
    return t;
  };
  weight = std::clamp(weight, 0.0, 1.0);
  m.terms.clear();
  if (weight < 1) m.terms.push_back(term(from, 1 - weight));
  if (weight > 0) m.terms.push_back(term(to, weight));
  for (const Prim& p : m.prims) {
    if (p.billboard) continue;  // lit per frame in setupFrame
    const size_t nodes = static_cast<size_t>(p.gnu * p.gnv);
    m.fillGrid(p.origin, p.u, p.w, p.su, p.sv, p.gnu, p.gnv, p.normal, m.grids.data() + p.gridOffset);
    m.fillGrid(p.origin, p.u, p.w, p.su, p.sv, p.gnu, p.gnv, -p.normal, m.grids.data() + p.gridOffset + 3 * nodes);
  }
}

void setupFrame(const Scene& m, const Camera& cam, Scratch& s) {
  const CameraIntrinsics& k = cam.intrinsics();
  const Eigen::Matrix3d Rt = cam.pose().R.transpose();
  const Eigen::Vector3d eye = cam.pose().t;
  const float fx = static_cast<float>(k.fx()), fy = static_cast<float>(k.fy());
  const float cx = static_cast<float>(k.cx()), cy = static_cast<float>(k.cy());
  s.fprims.resize(m.prims.size());
  if (s.bbGrids.size() < m.bbGridFloats + 1) s.bbGrids.resize(m.bbGridFloats + 1);  // + 1: see m.grids
  auto toC = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = Rt * (p - eye);
    return V3{static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())};
  };
  auto dirC = [&](const Eigen::Vector3d& d) {
    const Eigen::Vector3d c = Rt * d;
    return V3{static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())};
  };
  for (size_t i = 0; i < m.prims.size(); ++i) {
    const Prim& p = m.prims[i];
    FramePrim& f = s.fprims[i];
    f.valid = false;
    Eigen::Vector3d origin = p.origin, u = p.u, w = p.w, normal = p.normal;
    double su = p.su, sv = p.sv;
    std::array<Eigen::Vector3d, 4> bb;
    const Eigen::Vector3d* verts = p.v.data();
    if (p.billboard) {
      bb = regionCorners(p.region, eye);
      verts = bb.data();
      u = (bb[1] - bb[0]).normalized();
      w = (bb[3] - bb[0]).normalized();
      normal = u.cross(w);
      origin = bb[0];
      su = p.region.width;
      sv = p.region.height;
    }
    f.nv = p.nv;
    bool anyFront = false;
    for (int j = 0; j < p.nv; ++j) {
      f.vc[j] = toC(verts[j]);
      anyFront |= f.vc[j].z > kNear;
    }
    if (!anyFront) continue;
    f.n = dirC(normal);
    f.oc = toC(origin);
    f.uc = dirC(u);
    f.wc = dirC(w);
    f.dd = dot(f.n, f.oc);
    if (std::abs(f.dd) < 1e-6f) continue;  // edge-on
    const bool front = f.dd < 0;           // camera on the side the normal points to
    f.visibleNormal = front ? normal : Eigen::Vector3d(-normal);
    f.iA = f.n.x / (fx * f.dd);
    f.iB = f.n.y / (fy * f.dd);
    f.iC = (f.n.z - f.n.x * cx / fx - f.n.y * cy / fy) / f.dd;
    f.sA = f.uc.x / fx;
    f.sB = f.uc.y / fy;
    f.sC = f.uc.z - f.uc.x * cx / fx - f.uc.y * cy / fy;
    f.s0 = dot(f.uc, f.oc);
    f.tA = f.wc.x / fx;
    f.tB = f.wc.y / fy;
    f.tC = f.wc.z - f.wc.x * cx / fx - f.wc.y * cy / fy;
    f.t0 = dot(f.wc, f.oc);
    f.gnu = p.gnu;
    f.gnv = p.gnv;
    for (int c = 0; c < 3; ++c) f.refl[c] = p.refl[c];
    f.label = p.label;
    f.icu = static_cast<float>((p.gnu - 1) / su);
    f.icv = static_cast<float>((p.gnv - 1) / sv);
    for (int j = 0; j < p.nv; ++j) {
      const V3 d{f.vc[j].x - f.oc.x, f.vc[j].y - f.oc.y, f.vc[j].z - f.oc.z};
      f.poly2[j] = V2{dot(d, f.uc), dot(d, f.wc)};
    }
    if (p.billboard) {
      float* g = s.bbGrids.data() + m.billboardGridOffset[i];
      m.fillGrid(origin, u, w, su, sv, p.gnu, p.gnv, normal, g);
      f.grid = g;
    } else {
      f.grid = m.grids.data() + p.gridOffset + (front ? 0 : 3 * static_cast<size_t>(p.gnu * p.gnv));
    }
    f.valid = true;
  }
}

}  // namespace sim::detail

}  // namespace cp
