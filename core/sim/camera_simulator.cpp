// Camera simulator: scanline rasterizer into a sub-sample z/id buffer, cheap
// grid-interpolated Lambertian lighting, then the camera pipeline (motion blur,
// vignetting, gain/exposure, clipping, gamma, BT.601 full-range YCbCr, chroma
// shift, counter-based sensor noise). See docs/simulator.md.
#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/util/hash.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <tuple>
#include <vector>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <vector>

#include "chromaplan/util/math.hpp"

namespace cp {

namespace {

constexpr float kNear = 0.02f;       // near clipping plane (metres of camera depth)
constexpr int kMaxVerts = 32;        // after clipping a 24-gon
constexpr int kGammaLutSize = 4096;  // indexed by sqrt(linear)
constexpr int kVigLutSize = 1024;    // indexed by r^2
constexpr uint32_t kNoId = 0xFFFFFFFFu;

struct V3 {
  float x, y, z;
};
struct V2 {
  float x, y;
};

// Planck spectral radiance (arbitrary units) at wavelength `nm` for temperature `k`.
double planck(double nm, double k) {
  const double l = nm * 1e-9;
  const double c2 = 1.4387769e-2;  // m K
  return 1.0 / (l * l * l * l * l * (std::exp(c2 / (l * k)) - 1.0));
}

PlacedRegion zeroRegion() {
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
  size_t gridOffset = 0;  // into Impl::grids (floats, 3 per node, front grid then back grid)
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

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

inline float dot(const V3& a, const V3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

}  // namespace

Eigen::Vector3d kelvinToRgb(double kelvin, double whitePoint) {
  const double nm[3] = {610, 550, 465};
  Eigen::Vector3d c;
  for (int i = 0; i < 3; ++i) c[i] = planck(nm[i], kelvin) / planck(nm[i], whitePoint);
  const double y = 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
  return c / y;
}

std::atomic<uint64_t> g_simulatorSerial{0};

struct CameraSimulator::Impl {
  uint64_t serial = ++g_simulatorSerial;  // unique per simulator: keys per-thread caches
  std::vector<Prim> prims;
  std::vector<float> grids;
  std::vector<int> billboardGridOffset;  // per prim, offset into scratch bbGrids (-1 if static)
  size_t bbGridFloats = 0;
  // Lighting
  double ambient = 0.5, intensity = 1;
  Eigen::Vector3d ambientRgb{1, 1, 1};
  struct L {
    Eigen::Vector3d pos, rgb;
  };
  std::vector<L> lights;
  Eigen::Vector2d gradient{0, 0};
  double cell = 0.25;
  float gammaLut[kGammaLutSize + 1];
  float vigLut[kVigLutSize + 1];

  Eigen::Vector3d irradiance(const Eigen::Vector3d& p, const Eigen::Vector3d& n) const {
    Eigen::Vector3d e = ambient * ambientRgb;
    for (const auto& l : lights) {
      const Eigen::Vector3d d = l.pos - p;
      const double d2 = d.squaredNorm();
      const double cosT = n.dot(d) / std::sqrt(std::max(d2, 1e-12));
      if (cosT > 0) e += l.rgb * (cosT / (1.0 + d2));
    }
    const double g = std::max(0.0, 1.0 + gradient.x() * p.x() + gradient.y() * p.y());
    return e * (intensity * g);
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

CameraSimulator::CameraSimulator(const World& world, const Illumination& light, const SimulatorConfig& cfg)
    : world_(world), light_(light), cfg_(cfg) {
  cfg_.supersample = std::clamp(cfg_.supersample, 1, 4);
  auto impl = std::make_shared<Impl>();
  Impl& m = *impl;
  m.ambient = light.ambient;
  m.intensity = light.intensity;
  m.ambientRgb = kelvinToRgb(light.ambientTemperature, cfg_.whitePoint);
  for (const auto& l : light.lights)
    m.lights.push_back({l.position, kelvinToRgb(l.colorTemperature, cfg_.whitePoint) * l.intensity});
  m.gradient = light.gradient;
  m.cell = std::max(0.02, cfg_.lightCellSize);

  auto setRefl = [](Prim& p, const Eigen::Vector3d& r) {
    for (int c = 0; c < 3; ++c) p.refl[c] = static_cast<float>(std::max(0.0, r[c]));
  };

  // World regions.
  for (size_t oi = 0; oi < world_.objects.size(); ++oi) {
    const WorldObject& o = world_.objects[oi];
    if (o.kind == ObjectKind::Clutter && !cfg_.clutter) continue;
    for (size_t ri = 0; ri < o.regions.size(); ++ri) {
      const PlacedRegion pr = world_.place(static_cast<int>(oi), static_cast<int>(ri));
      if (pr.width <= 0 || pr.height <= 0) continue;
      Prim p;
      p.region = pr;
      p.billboard = pr.billboard;
      p.normal = pr.normal;
      const bool validColor = pr.colorIndex >= 0 && pr.colorIndex < static_cast<int>(world_.colors.size());
      if (validColor) {
        const ColorDef& cd = world_.colors[pr.colorIndex];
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
  if (cfg_.clutter) {
    const int n = 24;
    const double R = cfg_.roomRadius, H = cfg_.roomHeight;
    Prim floor, ceil;
    floor.nv = ceil.nv = n;
    floor.normal = ceil.normal = Eigen::Vector3d(0, 0, 1);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      floor.v[i] = Eigen::Vector3d(R * std::cos(a), R * std::sin(a), -0.003);
      ceil.v[i] = Eigen::Vector3d(R * std::cos(a), R * std::sin(a), H);
    }
    setRefl(floor, cfg_.floorReflectance);
    setRefl(ceil, cfg_.ceilingReflectance);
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
      setRefl(wall, cfg_.roomReflectance);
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
    Impl::frameOf(p);
    p.gnu = m.gridCount(p.su);
    p.gnv = m.gridCount(p.sv);
    p.gridOffset = m.grids.size();
    const size_t nodes = static_cast<size_t>(p.gnu * p.gnv);
    m.grids.resize(m.grids.size() + 6 * nodes);
    m.fillGrid(p.origin, p.u, p.w, p.su, p.sv, p.gnu, p.gnv, p.normal, m.grids.data() + p.gridOffset);
    m.fillGrid(p.origin, p.u, p.w, p.su, p.sv, p.gnu, p.gnv, -p.normal, m.grids.data() + p.gridOffset + 3 * nodes);
  }
  // One float of padding: evalE reads each node's three values as a 4-float vector.
  m.grids.push_back(0.0f);
  // Gamma LUT over sqrt(linear) in [0,1] -> 8-bit encoded value.
  for (int i = 0; i <= kGammaLutSize; ++i) {
    const double x = static_cast<double>(i) / kGammaLutSize;
    m.gammaLut[i] = static_cast<float>(255.0 * std::pow(x * x, cfg_.gamma));
  }
  // Vignetting: encoded luminance falls by (1 - vignetting r^2), so the linear factor
  // is that to the power 1/gamma.
  for (int i = 0; i <= kVigLutSize; ++i) {
    const double r2 = static_cast<double>(i) / kVigLutSize;
    const double enc = std::max(0.0, 1.0 - cfg_.vignetting * r2);
    m.vigLut[i] = static_cast<float>(std::pow(enc, 1.0 / std::max(cfg_.gamma, 1e-3)));
  }
  impl_ = impl;
}

Camera CameraSimulator::jitteredCamera(const Camera& camera, const CameraMotion& motion) const {
  if (!motion.walking || (cfg_.gaitPitch == 0 && cfg_.gaitRoll == 0)) return camera;
  const double ph = motion.gaitPhase;
  // Two pitch bobs and one roll sway per gait cycle; amplitudes are rms values.
  const double pitch = std::sqrt(2.0) * cfg_.gaitPitch * std::sin(4 * kPi * ph);
  const double roll = std::sqrt(2.0) * cfg_.gaitRoll * std::sin(2 * kPi * ph);
  CameraPose p = camera.pose();
  const Eigen::Vector3d right = p.R.col(0), down = p.R.col(1), fwd = p.R.col(2);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const Eigen::Vector3d fwd2 = cp * fwd - sp * down;
  const Eigen::Vector3d down2 = cp * down + sp * fwd;
  const double cr = std::cos(roll), sr = std::sin(roll);
  p.R.col(0) = cr * right + sr * down2;
  p.R.col(1) = -sr * right + cr * down2;
  p.R.col(2) = fwd2;
  return Camera(camera.intrinsics(), p);
}

double CameraSimulator::blurPixels(const Camera& camera, const CameraMotion& motion) const {
  return std::max(0.0, cfg_.motionBlur) * std::abs(motion.turn + motion.headPanRate) * cfg_.shutterTime *
         camera.intrinsics().fx();
}

namespace {

// Per-frame setup shared by both renderers: camera-space geometry and lighting hooks.
template <class ImplT>
void setupFrame(const ImplT& m, const Camera& cam, Scratch& s) {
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

// Three colour channels (lane 3 unused) of irradiance or radiance. Every operation works lane
// by lane, so the SSE2 and the scalar versions give the same bits as per-channel scalar code.
#if defined(__SSE2__)
using E4 = __m128;
inline E4 e4Zero() {
  return _mm_setzero_ps();
}
inline E4 e4Set1(float v) {
  return _mm_set1_ps(v);
}
inline E4 e4Load(const float* p) {
  return _mm_loadu_ps(p);
}
inline E4 e4Add(E4 a, E4 b) {
  return _mm_add_ps(a, b);
}
inline E4 e4Mul(E4 a, E4 b) {
  return _mm_mul_ps(a, b);
}
inline void e4Store3(E4 v, float* c0, float* c1, float* c2) {
  _mm_store_ss(c0, v);
  _mm_store_ss(c1, _mm_shuffle_ps(v, v, _MM_SHUFFLE(1, 1, 1, 1)));
  _mm_store_ss(c2, _mm_movehl_ps(v, v));
}
#else
struct E4 {
  float v[4];
};
inline E4 e4Zero() {
  return E4{{0, 0, 0, 0}};
}
inline E4 e4Set1(float v) {
  return E4{{v, v, v, v}};
}
inline E4 e4Load(const float* p) {
  return E4{{p[0], p[1], p[2], p[3]}};
}
inline E4 e4Add(E4 a, E4 b) {
  return E4{{a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2], a.v[3] + b.v[3]}};
}
inline E4 e4Mul(E4 a, E4 b) {
  return E4{{a.v[0] * b.v[0], a.v[1] * b.v[1], a.v[2] * b.v[2], a.v[3] * b.v[3]}};
}
inline void e4Store3(E4 v, float* c0, float* c1, float* c2) {
  *c0 = v.v[0];
  *c1 = v.v[1];
  *c2 = v.v[2];
}
#endif

// Grid-interpolated irradiance of prim f at continuous pixel (x, y). Reads four floats per
// node (the grids carry one float of padding at the end).
inline E4 evalE(const FramePrim& f, float x, float y) {
  const float w = std::max(f.iA * x + f.iB * y + f.iC, 1e-6f);
  const float iw = 1.0f / w;
  float fu = ((f.sA * x + f.sB * y + f.sC) * iw - f.s0) * f.icu;
  float fv = ((f.tA * x + f.tB * y + f.tC) * iw - f.t0) * f.icv;
  fu = std::clamp(fu, 0.0f, static_cast<float>(f.gnu - 1) - 1e-3f);
  fv = std::clamp(fv, 0.0f, static_cast<float>(f.gnv - 1) - 1e-3f);
  const int i0 = static_cast<int>(fu), j0 = static_cast<int>(fv);
  const float a = fu - static_cast<float>(i0), b = fv - static_cast<float>(j0);
  const float* g00 = f.grid + 3 * (j0 * f.gnu + i0);
  const float* g10 = g00 + 3;
  const float* g01 = g00 + 3 * f.gnu;
  const float* g11 = g01 + 3;
  const float w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
  // ((w00 g00 + w10 g10) + w01 g01) + w11 g11 per channel.
  const E4 e0 = e4Add(e4Mul(e4Set1(w00), e4Load(g00)), e4Mul(e4Set1(w10), e4Load(g10)));
  return e4Add(e4Add(e0, e4Mul(e4Set1(w01), e4Load(g01))), e4Mul(e4Set1(w11), e4Load(g11)));
}

// Scanline-fills the near-clipped projected polygon of f into the sub-sample buffers.
void rasterize(const FramePrim& f, uint32_t id, float bias, const CameraIntrinsics& k, int S, Scratch& s) {
  const int W = k.width * S, H = k.height * S;
  // Sutherland-Hodgman against z >= near.
  V3 clipped[kMaxVerts];
  int n = 0;
  for (int j = 0; j < f.nv; ++j) {
    const V3& a = f.vc[j];
    const V3& b = f.vc[(j + 1) % f.nv];
    const bool ina = a.z >= kNear, inb = b.z >= kNear;
    if (ina) clipped[n++] = a;
    if (ina != inb) {
      const float t = (kNear - a.z) / (b.z - a.z);
      clipped[n++] = V3{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), kNear};
    }
  }
  if (n < 3) return;
  const float fxs = static_cast<float>(k.fx()) * S, fys = static_cast<float>(k.fy()) * S;
  const float cxs = static_cast<float>(k.cx()) * S, cys = static_cast<float>(k.cy()) * S;
  V2 q[kMaxVerts];
  float xmin = 1e30f, xmax = -1e30f, ymin = 1e30f, ymax = -1e30f;
  for (int j = 0; j < n; ++j) {
    const float iz = 1.0f / clipped[j].z;
    q[j] = V2{cxs + fxs * clipped[j].x * iz, cys + fys * clipped[j].y * iz};
    xmin = std::min(xmin, q[j].x);
    xmax = std::max(xmax, q[j].x);
    ymin = std::min(ymin, q[j].y);
    ymax = std::max(ymax, q[j].y);
  }
  if (xmax < 0 || ymax < 0 || xmin > W || ymin > H) return;
  const int r0 = std::max(0, static_cast<int>(std::ceil(ymin - 0.5f)));
  const int r1 = std::min(H, static_cast<int>(std::ceil(ymax - 0.5f)));
  if (r0 >= r1) return;
  // Edges with their slopes.
  struct Edge {
    float y0, y1, x0, dxdy;
  };
  Edge edges[kMaxVerts];
  int ne = 0;
  for (int j = 0; j < n; ++j) {
    V2 a = q[j], b = q[(j + 1) % n];
    if (a.y == b.y) continue;
    if (a.y > b.y) std::swap(a, b);
    edges[ne++] = Edge{a.y, b.y, a.x, (b.x - a.x) / (b.y - a.y)};
  }
  const float A = f.iA * bias / S, B = f.iB * bias / S, C = f.iC * bias;
  float* zb = s.zbuf.data();
  uint32_t* ib = s.idbuf.data();
  for (int r = r0; r < r1; ++r) {
    const float y = static_cast<float>(r) + 0.5f;
    float xl = 1e30f, xr = -1e30f;
    for (int e = 0; e < ne; ++e) {
      if (y < edges[e].y0 || y > edges[e].y1) continue;
      const float x = edges[e].x0 + (y - edges[e].y0) * edges[e].dxdy;
      xl = std::min(xl, x);
      xr = std::max(xr, x);
    }
    if (xl > xr) continue;
    const int c0 = std::max(0, static_cast<int>(std::ceil(std::max(xl, -1.0f) - 0.5f)));
    const int c1 = std::min(W, static_cast<int>(std::ceil(std::min(xr, static_cast<float>(W) + 1.0f) - 0.5f)));
    const float base = B * y + C + A * 0.5f;
    float* zr = zb + static_cast<size_t>(r) * W;
    uint32_t* ir = ib + static_cast<size_t>(r) * W;
    int c = c0;
#if defined(__SSE2__)
    {
      const __m128 vA = _mm_set1_ps(A), vbase = _mm_set1_ps(base), four = _mm_set1_ps(4.0f);
      const __m128i vid = _mm_set1_epi32(static_cast<int>(id));
      // Column numbers as floats; stepping by 4 stays exact (integers far below 2^24), so z is
      // base + A * c for every sample with no accumulated drift.
      __m128 cf = _mm_add_ps(_mm_set1_ps(static_cast<float>(c)), _mm_set_ps(3, 2, 1, 0));
      for (; c + 4 <= c1; c += 4, cf = _mm_add_ps(cf, four)) {
        const __m128 z = _mm_add_ps(vbase, _mm_mul_ps(vA, cf));
        const __m128 old = _mm_loadu_ps(zr + c);
        const __m128 m = _mm_cmpgt_ps(z, old);
        // Spans are mostly wholly hidden or wholly in front: skip the blends then.
        const int bits = _mm_movemask_ps(m);
        if (bits == 0) continue;
        if (bits == 15) {
          _mm_storeu_ps(zr + c, z);
          _mm_storeu_si128(reinterpret_cast<__m128i*>(ir + c), vid);
          continue;
        }
        _mm_storeu_ps(zr + c, _mm_or_ps(_mm_and_ps(m, z), _mm_andnot_ps(m, old)));
        const __m128i mi = _mm_castps_si128(m);
        const __m128i oi = _mm_loadu_si128(reinterpret_cast<const __m128i*>(ir + c));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(ir + c),
                         _mm_or_si128(_mm_and_si128(mi, vid), _mm_andnot_si128(mi, oi)));
      }
    }
#endif
    for (; c < c1; ++c) {
      const float z = base + A * static_cast<float>(c);
      const bool m = z > zr[c];
      zr[c] = m ? z : zr[c];
      ir[c] = m ? id : ir[c];
    }
  }
}

// Label of a pixel from its S*S sub-sample labels: the most frequent; ties go to the
// sub-sample nearest the pixel centre ((S/2, S/2) in row-major order), then first seen.
inline uint8_t voteLabel(const uint8_t* l, int n, int centre) {
  bool same = true;
  for (int i = 1; i < n; ++i) same &= l[i] == l[0];
  if (same) return l[0];
  int best = -1, bestCount = 0;
  for (int i = 0; i < n; ++i) {
    int cnt = 0;
    for (int j = 0; j < n; ++j) cnt += l[j] == l[i];
    if (cnt > bestCount || (cnt == bestCount && i == centre)) {
      best = i;
      bestCount = cnt;
    }
  }
  // Prefer the centre sub-sample on ties.
  int cc = 0;
  for (int j = 0; j < n; ++j) cc += l[j] == l[centre];
  if (cc == bestCount) return l[centre];
  return l[best];
}

// Round to nearest and clip to 0..255 (values are far inside int range: |v| < 1e4).
inline uint8_t to8(float v) {
  int i = static_cast<int>(v + 256.5f) - 256;  // floor(v + 0.5) for v > -256
  i = i < 0 ? 0 : i;
  i = i > 255 ? 255 : i;
  return static_cast<uint8_t>(i);
}

// Motion blur (horizontal box of `len` pixels, clamped at the row ends), then the
// camera pipeline into 8-bit YCbCr.
template <class ImplT>
void finishFrame(const ImplT& m, const SimulatorConfig& cfg, int Wp, int Hp, double blurLen, uint64_t seed, Scratch& s,
                 cv::Mat& out) {
  float* lin = s.lin.data();  // R, G, B planes of Wp*Hp
  const size_t np = static_cast<size_t>(Wp) * Hp;
  if (blurLen > 0.05) {
    // Box of length L centred on each pixel: out[x] = (F(x+0.5+L/2) - F(x+0.5-L/2)) / L with F the
    // integral of the piecewise-constant row. The fractional offsets are the same for every x,
    // so interior pixels need two prefix-sum lookups; windows are clamped at the row ends.
    const float L = static_cast<float>(std::min(blurLen, static_cast<double>(Wp)));
    s.row.resize(static_cast<size_t>(3 * (Wp + 1)));
    const float a0 = 0.5f - L / 2, b0 = 0.5f + L / 2;
    const int ia = static_cast<int>(std::floor(a0)), ib = static_cast<int>(std::floor(b0));
    const float fa = a0 - static_cast<float>(ia), fb = b0 - static_cast<float>(ib);
    const float invL = 1.0f / L;
    // Pixels with xa = x + ia >= 0 and xb = x + ib < Wp are interior; the rest take the
    // clamped path. Splitting the row into [0, xs), [xs, xe), [xe, Wp) keeps each pixel on
    // the same path as a per-pixel test would, and lets the interior run branch-free.
    const int xs = std::clamp(-ia, 0, Wp), xe = std::clamp(Wp - ib, xs, Wp);
    for (int y = 0; y < Hp; ++y) {
      float* r[3];
      float* P[3];
      for (int c = 0; c < 3; ++c) {
        r[c] = lin + c * np + static_cast<size_t>(y) * Wp;
        P[c] = s.row.data() + c * static_cast<size_t>(Wp + 1);
        P[c][0] = 0;
      }
      // The three channels' prefix sums are independent chains: running them in one loop, with
      // the running sums in registers, overlaps their add latencies (same adds, same order).
      float acc0 = 0, acc1 = 0, acc2 = 0;
      for (int x = 0; x < Wp; ++x) {
        acc0 += r[0][x];
        acc1 += r[1][x];
        acc2 += r[2][x];
        P[0][x + 1] = acc0;
        P[1][x + 1] = acc1;
        P[2][x + 1] = acc2;
      }
      for (int c = 0; c < 3; ++c) {
        const float* Pc = P[c];
        float* rc = r[c];
        auto F = [&](float t) {  // integral over [0, t], t clamped to the row
          t = std::clamp(t, 0.0f, static_cast<float>(Wp));
          const int i = std::min(static_cast<int>(t), Wp - 1);
          return Pc[i] + (t - static_cast<float>(i)) * (Pc[i + 1] - Pc[i]);
        };
        auto edge = [&](int x) {
          const float a = std::max(0.0f, static_cast<float>(x) + a0);
          const float b = std::min(static_cast<float>(Wp), static_cast<float>(x) + b0);
          rc[x] = (F(b) - F(a)) / std::max(b - a, 1e-6f);
        };
        for (int x = 0; x < xs; ++x) edge(x);
        int x = xs;
#if defined(__SSE2__)
        {
          const __m128 vfa = _mm_set1_ps(fa), vfb = _mm_set1_ps(fb), vinv = _mm_set1_ps(invL);
          for (; x + 4 <= xe; x += 4) {
            const __m128 pa0 = _mm_loadu_ps(Pc + x + ia), pa1 = _mm_loadu_ps(Pc + x + ia + 1);
            const __m128 pb0 = _mm_loadu_ps(Pc + x + ib), pb1 = _mm_loadu_ps(Pc + x + ib + 1);
            const __m128 Fa = _mm_add_ps(pa0, _mm_mul_ps(vfa, _mm_sub_ps(pa1, pa0)));
            const __m128 Fb = _mm_add_ps(pb0, _mm_mul_ps(vfb, _mm_sub_ps(pb1, pb0)));
            _mm_storeu_ps(rc + x, _mm_mul_ps(_mm_sub_ps(Fb, Fa), vinv));
          }
        }
#endif
        for (; x < xe; ++x) {
          const int xa = x + ia, xb = x + ib;
          const float Fa = Pc[xa] + fa * (Pc[xa + 1] - Pc[xa]);
          const float Fb = Pc[xb] + fb * (Pc[xb + 1] - Pc[xb]);
          rc[x] = (Fb - Fa) * invL;
        }
        for (x = xe; x < Wp; ++x) edge(x);
      }
    }
  }
  out.create(Hp, Wp, CV_8UC3);
  const float kexp = static_cast<float>(cfg.gain * cfg.exposure);
  // Per-pixel vignetting factor (times gain*exposure) and chroma shift, cached per thread.
  if (s.vigKey != std::make_tuple(m.serial, Wp, Hp)) {
    s.vigKey = std::make_tuple(m.serial, Wp, Hp);
    s.vig.resize(np);
    s.shiftMap.resize(np);
    const float cx = Wp / 2.0f, cy = Hp / 2.0f;
    const float ir2 = 1.0f / (cx * cx + cy * cy);
    for (int y = 0; y < Hp; ++y)
      for (int x = 0; x < Wp; ++x) {
        const float dx = x + 0.5f - cx, dy = y + 0.5f - cy;
        const float r2 = std::min(1.0f, (dx * dx + dy * dy) * ir2);
        const size_t p = static_cast<size_t>(y) * Wp + x;
        s.vig[p] = kexp * m.vigLut[static_cast<int>(r2 * kVigLutSize + 0.5f)];
        s.shiftMap[p] = static_cast<float>(cfg.vignetteChromaShift) * r2;
      }
  }
  // Irwin-Hall(4) of 5-bit uniforms 0..31: mean 62, sd sqrt(4 * (32^2 - 1) / 12) = 18.47.
  const double kSd = std::sqrt(4.0 * (32.0 * 32.0 - 1.0) / 12.0);
  const float kY = static_cast<float>(cfg.noiseSigmaY / kSd), kC = static_cast<float>(cfg.noiseSigmaC / kSd);
  const uint64_t s0 = splitmix64(seed);
  const float lutScale = static_cast<float>(kGammaLutSize);
  s.qRow.resize(static_cast<size_t>(4 * Wp));
  s.eRow.resize(static_cast<size_t>(3 * Wp));
  int* q = s.qRow.data();
  // Noise sums minus 62 per channel (int), filled by the hash loop.
  int* nzi[3] = {s.qRow.data() + Wp, s.qRow.data() + 2 * Wp, s.qRow.data() + 3 * Wp};
  float* e[3] = {s.eRow.data(), s.eRow.data() + Wp, s.eRow.data() + 2 * Wp};
  // The 5-bit fields 0, 2, ..., 10 of the hash; (h & kEven) + ((h >> 5) & kEven) holds the
  // pair sums f(2k) + f(2k+1) (<= 62) in 10-bit slots at bit 10k, so adding the slots two
  // by two gives the three sums of four fields with a handful of operations.
  constexpr uint64_t kEven = 0x1Full | 0x1Full << 10 | 0x1Full << 20 | 0x1Full << 30 | 0x1Full << 40 | 0x1Full << 50;
  for (int y = 0; y < Hp; ++y) {
    uint8_t* o = out.ptr<uint8_t>(y);
    const size_t rowOff = static_cast<size_t>(y) * Wp;
    const float* vr = s.vig.data() + rowOff;
    const float* sh = s.shiftMap.data() + rowOff;
    // Exposure, vignetting, clipping, sqrt-domain gamma table.
    for (int c = 0; c < 3; ++c) {
      const float* Lr = lin + c * np + rowOff;
      int i0 = 0;
#if defined(__SSE2__)
      {
        const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f), sc = _mm_set1_ps(lutScale),
                     half = _mm_set1_ps(0.5f);
        for (; i0 + 4 <= Wp; i0 += 4) {
          __m128 v = _mm_mul_ps(_mm_loadu_ps(Lr + i0), _mm_loadu_ps(vr + i0));
          v = _mm_min_ps(_mm_max_ps(v, zero), one);
          const __m128 t = _mm_add_ps(_mm_mul_ps(_mm_sqrt_ps(v), sc), half);
          _mm_storeu_si128(reinterpret_cast<__m128i*>(q + i0), _mm_cvttps_epi32(t));
        }
      }
#endif
      for (int i = i0; i < Wp; ++i) {
        const float v = std::min(std::max(Lr[i] * vr[i], 0.0f), 1.0f);
        q[i] = static_cast<int>(std::sqrt(v) * lutScale + 0.5f);
      }
      float* ec = e[c];
      for (int i = 0; i < Wp; ++i) ec[i] = m.gammaLut[q[i]];
    }
    // Noise: one counter-based hash per pixel -> three Irwin-Hall(4) samples of 5-bit
    // uniforms (fields 0-3 Y, 4-7 Cb, 8-11 Cr).
    const uint64_t rowBase = s0 + rowOff;
    for (int x = 0; x < Wp; ++x) {
      const uint64_t h = splitmix64(rowBase + static_cast<uint64_t>(x));
      uint64_t t = (h & kEven) + ((h >> 5) & kEven);
      t += t >> 10;
      nzi[0][x] = static_cast<int>(t & 1023u) - 62;
      nzi[1][x] = static_cast<int>((t >> 20) & 1023u) - 62;
      nzi[2][x] = static_cast<int>((t >> 40) & 1023u) - 62;
    }
    // BT.601 full range + chroma shift + noise, rounded and clipped to 0..255, interleaved.
    // The vector and scalar paths evaluate the same float expressions in the same order.
    int x0 = 0;
#if defined(__SSE2__)
    {
      const __m128 vkY = _mm_set1_ps(kY), vkC = _mm_set1_ps(kC), c128 = _mm_set1_ps(128.0f);
      const __m128 yr = _mm_set1_ps(0.299f), yg = _mm_set1_ps(0.587f), yb = _mm_set1_ps(0.114f);
      const __m128 br = _mm_set1_ps(0.168736f), bg = _mm_set1_ps(0.331264f), half = _mm_set1_ps(0.5f);
      const __m128 rg = _mm_set1_ps(0.418688f), rb = _mm_set1_ps(0.081312f);
      const __m128 off = _mm_set1_ps(256.5f);
      const __m128i sub = _mm_set1_epi32(256), zero = _mm_setzero_si128();
      const __m128i lo24 = _mm_set1_epi64x(0xFFFFFFll), hi24 = _mm_set1_epi64x(0xFFFFFF000000ll);
      // Round (truncate(v + 256.5) - 256) four values, then saturate to 0..255 by the packs.
      auto round4 = [&](__m128 v) { return _mm_sub_epi32(_mm_cvttps_epi32(_mm_add_ps(v, off)), sub); };
      for (; x0 + 8 <= Wp; x0 += 8) {
        __m128i c8[3];
        __m128i r32[3][2];
        for (int h = 0; h < 2; ++h) {
          const int xh = x0 + 4 * h;
          const __m128 R = _mm_loadu_ps(e[0] + xh), G = _mm_loadu_ps(e[1] + xh), B = _mm_loadu_ps(e[2] + xh);
          const __m128 sv = _mm_loadu_ps(sh + xh);
          const __m128 n0 =
              _mm_mul_ps(vkY, _mm_cvtepi32_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(nzi[0] + xh))));
          const __m128 n1 = _mm_add_ps(
              _mm_mul_ps(vkC, _mm_cvtepi32_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(nzi[1] + xh)))), sv);
          const __m128 n2 = _mm_sub_ps(
              _mm_mul_ps(vkC, _mm_cvtepi32_ps(_mm_loadu_si128(reinterpret_cast<const __m128i*>(nzi[2] + xh)))), sv);
          const __m128 Y =
              _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(yr, R), _mm_mul_ps(yg, G)), _mm_mul_ps(yb, B)), n0);
          const __m128 Cb = _mm_add_ps(
              _mm_add_ps(_mm_sub_ps(_mm_sub_ps(c128, _mm_mul_ps(br, R)), _mm_mul_ps(bg, G)), _mm_mul_ps(half, B)), n1);
          const __m128 Cr = _mm_add_ps(
              _mm_sub_ps(_mm_sub_ps(_mm_add_ps(c128, _mm_mul_ps(half, R)), _mm_mul_ps(rg, G)), _mm_mul_ps(rb, B)), n2);
          r32[0][h] = round4(Y);
          r32[1][h] = round4(Cb);
          r32[2][h] = round4(Cr);
        }
        for (int c = 0; c < 3; ++c) {
          const __m128i p16 = _mm_packs_epi32(r32[c][0], r32[c][1]);
          c8[c] = _mm_packus_epi16(p16, p16);  // 8 bytes in the low half
        }
        // Y Cb Cr 0 per 32-bit lane, then two pixels (6 bytes) per 64-bit lane.
        const __m128i ycb = _mm_unpacklo_epi8(c8[0], c8[1]);
        const __m128i cr0 = _mm_unpacklo_epi8(c8[2], zero);
        const __m128i px[2] = {_mm_unpacklo_epi16(ycb, cr0), _mm_unpackhi_epi16(ycb, cr0)};
        uint8_t* ox = o + 3 * x0;
        for (int h = 0; h < 2; ++h) {
          const __m128i pair = _mm_or_si128(_mm_and_si128(px[h], lo24), _mm_and_si128(_mm_srli_epi64(px[h], 8), hi24));
          const uint64_t p01 = static_cast<uint64_t>(_mm_cvtsi128_si64(pair));
          const uint64_t p23 = static_cast<uint64_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(pair, pair)));
          std::memcpy(ox + 12 * h, &p01, 6);
          std::memcpy(ox + 12 * h + 6, &p23, 6);
        }
      }
    }
#endif
    for (int x = x0; x < Wp; ++x) {
      const float R = e[0][x], G = e[1][x], B = e[2][x];
      const float n0 = kY * static_cast<float>(nzi[0][x]);
      const float n1 = kC * static_cast<float>(nzi[1][x]) + sh[x];
      const float n2 = kC * static_cast<float>(nzi[2][x]) - sh[x];
      o[3 * x + 0] = to8(0.299f * R + 0.587f * G + 0.114f * B + n0);
      o[3 * x + 1] = to8(128.0f - 0.168736f * R - 0.331264f * G + 0.5f * B + n1);
      o[3 * x + 2] = to8(128.0f + 0.5f * R - 0.418688f * G - 0.081312f * B + n2);
    }
  }
}

// The shading pass of render() for S x S sub-samples per pixel (S a constant, so the id reads
// unroll): per pixel, the mean of its sub-samples' reflectance times irradiance, the latter
// evaluated at the pixel centre on each visible surface's plane, into s.lin; and the label.
template <int S>
void shade(Scratch& s, int Wp, int Hp, cv::Mat* labels) {
  constexpr int nss = S * S, centre = (S / 2) * S + S / 2;
  const int W = Wp * S;
  const size_t planeSize = static_cast<size_t>(Wp) * Hp;  // lin holds R, G, B planes
  const float inv = 1.0f / static_cast<float>(nss);
  const FramePrim* fp = s.fprims.data();
  for (int y = 0; y < Hp; ++y) {
    uint8_t* lrow = labels ? labels->ptr<uint8_t>(y) : nullptr;
    const uint32_t* idr[S];
    for (int a = 0; a < S; ++a) idr[a] = s.idbuf.data() + static_cast<size_t>(y * S + a) * W;
    float* L0 = s.lin.data() + static_cast<size_t>(y) * Wp;
    float* L1 = L0 + planeSize;
    float* L2 = L1 + planeSize;
    const float py = y + 0.5f;
    uint32_t prevId = kNoId;
    E4 prevE = e4Zero();
    for (int x = 0; x < Wp; ++x) {
      if (!(x & 1)) prevId = kNoId;
      uint32_t ids[nss];
      bool same = true;
      for (int a = 0; a < S; ++a)
        for (int b = 0; b < S; ++b) {
          const uint32_t id = idr[a][x * S + b];
          ids[a * S + b] = id;
          same &= id == ids[0];
        }
      const float px = x + 0.5f;
      if (same) {
        if (ids[0] == kNoId) {
          L0[x] = L1[x] = L2[x] = 0;
          if (lrow) lrow[x] = 0;
        } else {
          // Irradiance is smooth: a pixel whose left neighbour (even x) was the same surface
          // reuses that neighbour's irradiance (halves the lighting cost; <= 1 px offset).
          const FramePrim& f = fp[ids[0]];
          if (!((x & 1) && ids[0] == prevId)) {
            prevE = evalE(f, px, py);
            prevId = ids[0];
          }
          e4Store3(e4Mul(e4Load(f.refl), prevE), L0 + x, L1 + x, L2 + x);
          if (lrow) lrow[x] = f.label;
        }
        continue;
      }
      E4 acc = e4Zero();
      E4 es[nss];
      uint8_t lab[nss];
      for (int q = 0; q < nss; ++q) {
        if (ids[q] == kNoId) {
          lab[q] = 0;
          continue;
        }
        const FramePrim& f = fp[ids[q]];
        // A surface seen by several sub-samples has one irradiance (all are lit at the centre).
        int seen = -1;
        for (int r = 0; r < q && seen < 0; ++r)
          if (ids[r] == ids[q]) seen = r;
        es[q] = seen >= 0 ? es[seen] : evalE(f, px, py);
        acc = e4Add(acc, e4Mul(e4Load(f.refl), es[q]));
        lab[q] = f.label;
      }
      e4Store3(e4Mul(acc, e4Set1(inv)), L0 + x, L1 + x, L2 + x);
      if (lrow) lrow[x] = voteLabel(lab, nss, centre);
    }
  }
}

}  // namespace

void CameraSimulator::render(const Camera& camera0, const CameraMotion& motion, uint64_t frameSeed, cv::Mat& ycbcr,
                             cv::Mat* labels) const {
  const Impl& m = *impl_;
  const Camera camera = jitteredCamera(camera0, motion);
  const CameraIntrinsics& k = camera.intrinsics();
  const int S = cfg_.supersample, Wp = k.width, Hp = k.height, W = Wp * S, H = Hp * S;
  Scratch& s = scratch();
  const size_t nsub = static_cast<size_t>(W) * H;
  // memset instead of assign(): same contents (0.0f is all-zero bits, kNoId all-one bits), but
  // the library memset is several times faster than the element loop assign() compiles to.
  s.zbuf.resize(nsub);
  s.idbuf.resize(nsub);
  static_assert(kNoId == 0xFFFFFFFFu, "idbuf is cleared bytewise");
  std::memset(s.zbuf.data(), 0, nsub * sizeof(float));
  std::memset(s.idbuf.data(), 0xFF, nsub * sizeof(uint32_t));
  s.lin.resize(static_cast<size_t>(Wp) * Hp * 3);
  setupFrame(m, camera, s);
  for (size_t i = 0; i < m.prims.size(); ++i)
    if (s.fprims[i].valid) rasterize(s.fprims[i], static_cast<uint32_t>(i), m.prims[i].bias, k, S, s);

  if (labels) labels->create(Hp, Wp, CV_8UC1);
  switch (S) {
    case 1:
      shade<1>(s, Wp, Hp, labels);
      break;
    case 2:
      shade<2>(s, Wp, Hp, labels);
      break;
    case 3:
      shade<3>(s, Wp, Hp, labels);
      break;
    default:
      shade<4>(s, Wp, Hp, labels);
      break;
  }
  finishFrame(m, cfg_, Wp, Hp, blurPixels(camera, motion), frameSeed, s, ycbcr);
}

void CameraSimulator::renderReference(const Camera& camera0, const CameraMotion& motion, uint64_t frameSeed,
                                      cv::Mat& ycbcr, cv::Mat* labels) const {
  const Impl& m = *impl_;
  const Camera camera = jitteredCamera(camera0, motion);
  const CameraIntrinsics& k = camera.intrinsics();
  const int S = cfg_.supersample, Wp = k.width, Hp = k.height;
  Scratch& s = scratch();
  s.lin.assign(static_cast<size_t>(Wp) * Hp * 3, 0.0f);
  setupFrame(m, camera, s);
  if (labels) labels->create(Hp, Wp, CV_8UC1);
  const double fx = k.fx(), fy = k.fy(), cx = k.cx(), cy = k.cy();
  const Eigen::Matrix3d& R = camera.pose().R;
  const Eigen::Vector3d& t = camera.pose().t;
  const int nss = S * S, centre = (S / 2) * S + S / 2;
  uint8_t lab[16];
  for (int y = 0; y < Hp; ++y)
    for (int x = 0; x < Wp; ++x) {
      double acc[3] = {0, 0, 0};
      for (int a = 0; a < S; ++a)
        for (int b = 0; b < S; ++b) {
          const double u = x + (b + 0.5) / S, v = y + (a + 0.5) / S;
          const double dxn = (u - cx) / fx, dyn = (v - cy) / fy;  // ray (dxn, dyn, 1) in camera space
          int best = -1;
          double bestW = 0, bestZ = 0;
          for (size_t i = 0; i < m.prims.size(); ++i) {
            const FramePrim& f = s.fprims[i];
            if (!f.valid) continue;
            const double den = f.n.x * dxn + f.n.y * dyn + f.n.z;
            if (std::abs(den) < 1e-12) continue;
            const double z = f.dd / den;
            if (z < kNear) continue;
            const double w = m.prims[i].bias / z;
            if (w <= bestW) continue;
            const double P[3] = {dxn * z - f.oc.x, dyn * z - f.oc.y, z - f.oc.z};
            const double ps = P[0] * f.uc.x + P[1] * f.uc.y + P[2] * f.uc.z;
            const double pt = P[0] * f.wc.x + P[1] * f.wc.y + P[2] * f.wc.z;
            // Inside the convex polygon (either winding).
            int pos = 0, neg = 0;
            for (int j = 0; j < f.nv; ++j) {
              const V2& p0 = f.poly2[j];
              const V2& p1 = f.poly2[(j + 1) % f.nv];
              const double cr = (p1.x - p0.x) * (pt - p0.y) - (p1.y - p0.y) * (ps - p0.x);
              pos += cr > 0;
              neg += cr < 0;
            }
            if (pos && neg) continue;
            best = static_cast<int>(i);
            bestW = w;
            bestZ = z;
          }
          if (best < 0) {
            lab[a * S + b] = 0;
            continue;
          }
          const Eigen::Vector3d pw = R * Eigen::Vector3d(dxn * bestZ, dyn * bestZ, bestZ) + t;
          const Eigen::Vector3d e = m.irradiance(pw, s.fprims[best].visibleNormal);
          const Prim& p = m.prims[best];
          for (int c = 0; c < 3; ++c) acc[c] += p.refl[c] * e[c];
          lab[a * S + b] = p.label;
        }
      const size_t pix = static_cast<size_t>(y) * Wp + x;
      for (int c = 0; c < 3; ++c) s.lin[c * static_cast<size_t>(Wp) * Hp + pix] = static_cast<float>(acc[c] / nss);
      if (labels) labels->at<uint8_t>(y, x) = voteLabel(lab, nss, centre);
    }
  finishFrame(m, cfg_, Wp, Hp, blurPixels(camera, motion), frameSeed, s, ycbcr);
}

}  // namespace cp
