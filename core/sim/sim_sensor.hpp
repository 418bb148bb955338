// Private to core/sim: the sensor pipeline shared by both renderers. From the linear
// RGB planes in Scratch::lin to 8-bit YCbCr: motion blur, vignetting, gain/exposure,
// clipping, gamma, BT.601 full-range YCbCr, chroma shift and counter-based noise.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "chromaplan/sim/camera_simulator.hpp"
#include "chromaplan/sim/sim_scene.hpp"

namespace cp::sim::detail {

constexpr int kGammaLutSize = 4096;  // indexed by sqrt(linear)
constexpr int kVigLutSize = 1024;    // indexed by r^2

// Lookup tables fixed by the config.
struct SensorTables {
  float gammaLut[kGammaLutSize + 1];
  float vigLut[kVigLutSize + 1];
};
SensorTables buildSensorTables(const SimulatorConfig& cfg);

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

// Motion blur (horizontal box of `len` pixels, clamped at the row ends), then the
// camera pipeline into 8-bit YCbCr.
// `serial` identifies the simulator (keys the per-thread vignetting cache).
void finishFrame(const SensorTables& m, uint64_t serial, const SimulatorConfig& cfg, int Wp, int Hp, double blurLen,
                 uint64_t seed, Scratch& s, cv::Mat& out);

}  // namespace cp::sim::detail
