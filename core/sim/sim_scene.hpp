// Private to core/sim: the simulator's scene (renderable polygons with their static
// irradiance grids, and the lights), the per-frame camera-space copy both renderers
// read, and the per-thread scratch buffers. Built once per CameraSimulator.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <vector>

#include "chromaplan/robot/camera.hpp"
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/world/world.hpp"

namespace cp::sim::detail {

constexpr float kNear = 0.02f;  // near clipping plane (metres of camera depth)
constexpr int kMaxVerts = 32;   // after clipping a 24-gon
constexpr uint32_t kNoId = 0xFFFFFFFFu;

struct V3 {
  float x, y, z;
};
struct V2 {
  float x, y;
};

inline float dot(const V3& a, const V3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

inline PlacedRegion zeroRegion() {
  PlacedRegion r;
  r.center = r.u = r.v = r.normal = Eigen::Vector3d::Zero();
  return r;
}

// A static description of one renderable convex planar polygon.
struct Prim {
  int nv = 0;
  std::array<Eigen::Vector3d, 24> v{};  // world vertices (static prims)
  bool billboard = false;
  PlacedRegion region = zeroRegion();  // for billboards (corners depend on the eye)
  Eigen::Vector3d normal{0, 0, 1};
  float refl[3] = {0.5f, 0.5f, 0.5f};
  uint8_t label = 0;
  float bias = 1.0f;  // multiplies 1/z in the depth test (ground layer priority)
  // Static irradiance grid (front side then back side), nodes gnu x gnv over the
  // bounding rectangle [0,su]x[0,sv] of the polygon in (u,v) from `origin`.
  Eigen::Vector3d origin{0, 0, 0}, u{1, 0, 0}, w{0, 1, 0};  // w = in-plane second axis
  double su = 0, sv = 0;
  int gnu = 2, gnv = 2;
  size_t gridOffset = 0;  // into Scene::grids (floats, 3 per node, front grid then back grid)
};

// Per-frame data of a prim, in camera and pixel coordinates.
struct FramePrim {
  bool valid = false;
  int nv = 0;
  V3 vc[24];                     // camera-space vertices
  V3 n;                          // camera-space normal
  float dd = 0;                  // plane: n . P = dd
  V3 oc, uc, wc;                 // origin and axes (camera space)
  float iA = 0, iB = 0, iC = 0;  // 1/z = iA x + iB y + iC (pixel coordinates, unbiased)
  float sA = 0, sB = 0, sC = 0, s0 = 0;
  float tA = 0, tB = 0, tC = 0, t0 = 0;
  const float* grid = nullptr;
  int gnu = 2, gnv = 2;
  float icu = 1, icv = 1;                  // 1 / cell size
  Eigen::Vector3d visibleNormal{0, 0, 1};  // world, facing the camera
  V2 poly2[24];                            // polygon in (u,w) plane coordinates (reference renderer)
  // Copies of the prim's reflectance (lane 3 zero) and label, next to the lighting data the
  // shading loop reads anyway.
  alignas(16) float refl[4] = {0, 0, 0, 0};
  uint8_t label = 0;
};

// Everything static the renderers need: the polygons, their irradiance grids and the lights.
struct Scene {
  uint64_t serial = 0;  // unique per simulator: keys per-thread caches
  std::vector<Prim> prims;
  std::vector<float> grids;
  std::vector<int> billboardGridOffset;  // per prim, offset into scratch bbGrids (-1 if static)
  size_t bbGridFloats = 0;
  // Lighting: the sum of weighted terms, one per illumination. One term of weight 1
  // normally; two during a change of light (weights 1 - a and a): light adds up, so
  // blending two lighting rigs is exact.
  struct L {
    Eigen::Vector3d pos, rgb;
  };
  struct Term {
    double weight = 1;
    double ambient = 0.5, intensity = 1;
    Eigen::Vector3d ambientRgb{1, 1, 1};
    std::vector<L> lights;
    Eigen::Vector2d gradient{0, 0};
  };
  std::vector<Term> terms;
  double cell = 0.25;

  Eigen::Vector3d irradiance(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (size_t k = 0; k < terms.size(); ++k) {
      const Term& t = terms[k];
      Eigen::Vector3d e = t.ambient * t.ambientRgb;
      for (const auto& l : t.lights) {
        const Eigen::Vector3d d = l.pos - p;
        const double d2 = d.squaredNorm();
        const double cosT = n.dot(d) / std::sqrt(std::max(d2, 1e-12));
        if (cosT > 0) e += l.rgb * (cosT / (1.0 + d2));
      }
      const double g = std::max(0.0, 1.0 + t.gradient.x() * p.x() + t.gradient.y() * p.y());
      const Eigen::Vector3d term = e * (t.intensity * g);
      // A lone term is used as it is, so a scene without a change renders as it always did.
      if (k == 0 && t.weight == 1)
        sum = term;
      else
        sum += t.weight * term;
    }
    return sum;
  }

  void fillGrid(const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& w, double su, double sv,
                int gnu, int gnv, const Eigen::Vector3d& n, float* out) const {
    for (int j = 0; j < gnv; ++j)
      for (int i = 0; i < gnu; ++i) {
        const Eigen::Vector3d p = origin + u * (su * i / (gnu - 1)) + w * (sv * j / (gnv - 1));
        const Eigen::Vector3d e = irradiance(p, n);
        float* o = out + 3 * (j * gnu + i);
        o[0] = static_cast<float>(e[0]);
        o[1] = static_cast<float>(e[1]);
        o[2] = static_cast<float>(e[2]);
      }
  }

  int gridCount(double extent) const { return std::clamp(static_cast<int>(std::ceil(extent / cell)) + 1, 2, 64); }

  // Sets origin/axes/extents from the vertices.
  static void frameOf(Prim& p) {
    Eigen::Vector3d u = p.v[1] - p.v[0];
    u.normalize();
    Eigen::Vector3d w = p.normal.cross(u).normalized();
    double umin = 1e30, umax = -1e30, wmin = 1e30, wmax = -1e30;
    for (int i = 0; i < p.nv; ++i) {
      const Eigen::Vector3d d = p.v[i] - p.v[0];
      umin = std::min(umin, d.dot(u));
      umax = std::max(umax, d.dot(u));
      wmin = std::min(wmin, d.dot(w));
      wmax = std::max(wmax, d.dot(w));
    }
    p.u = u;
    p.w = w;
    p.origin = p.v[0] + u * umin + w * wmin;
    p.su = std::max(umax - umin, 1e-6);
    p.sv = std::max(wmax - wmin, 1e-6);
  }
};

// The scene of `world` under `light` (clutter and the room as `cfg` says).
Scene buildScene(const World& world, const Illumination& light, const SimulatorConfig& cfg);
// Relights `m`: (1 - weight) x `from` + weight x `to`, and refills the static irradiance grids.
void relight(Scene& m, const Illumination& from, const Illumination& to, double weight, const SimulatorConfig& cfg);

struct Scratch {
  std::vector<float> zbuf;
  std::vector<uint32_t> idbuf;
  std::vector<float> lin;
  std::vector<float> row;
  std::vector<FramePrim> fprims;
  std::vector<float> bbGrids;
  std::vector<float> vig, shiftMap, eRow;
  std::vector<int> qRow;
  std::tuple<uint64_t, int, int> vigKey{0, 0, 0};  // (simulator serial, width, height)
};

// One per thread: render() is const and may run on several threads at once.
Scratch& scratch();

// Per-frame setup shared by both renderers: camera-space geometry and lighting hooks.
void setupFrame(const Scene& m, const Camera& cam, Scratch& s);

}  // namespace cp::sim::detail
