// The sensor pipeline (see sim_sensor.hpp) and the camera's motion during the exposure
// (gait jitter, blur length). See docs/simulator.md.
#include "chromaplan/sim/sim_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "chromaplan/util/hash.hpp"
#include "chromaplan/util/math.hpp"

namespace cp {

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

namespace sim::detail {

namespace {

// Round to nearest and clip to 0..255 (values are far inside int range: |v| < 1e4).
inline uint8_t to8(float v) {
  int i = static_cast<int>(v + 256.5f) - 256;  // floor(v + 0.5) for v > -256
  i = i < 0 ? 0 : i;
  i = i > 255 ? 255 : i;
  return static_cast<uint8_t>(i);
}

}  // namespace

SensorTables buildSensorTables(const SimulatorConfig& cfg) {
  SensorTables m;
  // Gamma LUT over sqrt(linear) in [0,1] -> 8-bit encoded value.
  for (int i = 0; i <= kGammaLutSize; ++i) {
    const double x = static_cast<double>(i) / kGammaLutSize;
    m.gammaLut[i] = static_cast<float>(255.0 * std::pow(x * x, cfg.gamma));
  }
  // Vignetting: encoded luminance falls by (1 - vignetting r^2), so the linear factor
  // is that to the power 1/gamma.
  for (int i = 0; i <= kVigLutSize; ++i) {
    const double r2 = static_cast<double>(i) / kVigLutSize;
    const double enc = std::max(0.0, 1.0 - cfg.vignetting * r2);
    m.vigLut[i] = static_cast<float>(std::pow(enc, 1.0 / std::max(cfg.gamma, 1e-3)));
  }
  return m;
}

void finishFrame(const SensorTables& m, uint64_t serial, const SimulatorConfig& cfg, int Wp, int Hp, double blurLen,
                 uint64_t seed, Scratch& s, cv::Mat& out) {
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
  if (s.vigKey != std::make_tuple(serial, Wp, Hp)) {
    s.vigKey = std::make_tuple(serial, Wp, Hp);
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

}  // namespace sim::detail

}  // namespace cp
