// The fast renderer: scanline rasterizer into a sub-sample z/id buffer, then a shading
// pass with grid-interpolated irradiance, then the sensor pipeline. See docs/simulator.md.
#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "chromaplan/sim/camera_simulator_impl.hpp"

namespace cp {

using namespace sim::detail;

namespace {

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
  const Scene& m = impl_->scene;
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
  finishFrame(impl_->sensor, m.serial, cfg_, Wp, Hp, blurPixels(camera, motion), frameSeed, s, ycbcr);
}

}  // namespace cp
