// The camera simulator: renders what the ERS-7 camera sees of a World, in
// YCbCr, plus a per-pixel ground-truth label image (0 = background/unknown,
// k = palette color k-1). It is deliberately not clean: illumination, gain,
// gamma, clipping, vignetting with chroma shift, sensor noise, mixed edge
// pixels, motion blur, gait jitter and background clutter are all modelled
// (see docs/simulator.md for the model and its defaults).
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>

#include "chromaplan/robot/camera.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

struct SimulatorConfig {
  int supersample = 2;       // sub-samples per pixel per axis (mixed pixels at edges), 1..4
  double gain = 1.0;         // camera gain applied before gamma
  double gamma = 1.0 / 2.2;  // encoding gamma
  double exposure = 1.0;
  double noiseSigmaY = 3.0;  // sensor noise, 8-bit units (1 sd)
  double noiseSigmaC = 2.5;
  double vignetting = 0.45;                           // fractional luminance loss in the image corners
  double vignetteChromaShift = 10;                    // Cb/Cr shift in the corners (8-bit units), ERS-7-like
  double motionBlur = 1.0;                            // scale of blur from the robot's velocities (0 disables)
  bool clutter = true;                                // render background clutter objects and the room beyond the walls
  Eigen::Vector3d roomReflectance{0.45, 0.42, 0.38};  // walls of the room around the field
  // --- added with the implementation (docs/simulator.md) ---
  Eigen::Vector3d floorReflectance{0.30, 0.27, 0.24};  // floor of the room beyond the carpet
  Eigen::Vector3d ceilingReflectance{0.70, 0.70, 0.68};
  double roomRadius = 5.0;        // metres: the room is a 24-sided prism around the field centre
  double roomHeight = 2.8;        // metres: ceiling height
  double whitePoint = 6500;       // kelvin rendered neutral (the camera's fixed white balance)
  double shutterTime = 1.0 / 80;  // seconds the sensor integrates (motion blur length)
  double gaitPitch = 0.015;       // gait jitter amplitude (rms radians) while walking
  double gaitRoll = 0.02;
  double lightCellSize = 0.25;  // metres: spacing of the per-region irradiance grid (fast path)
};

// The motion of the camera during the exposure, for blur and jitter.
struct CameraMotion {
  double forward = 0;      // m/s
  double turn = 0;         // rad/s
  double headPanRate = 0;  // rad/s
  double gaitPhase = 0;    // 0..1
  bool walking = false;
};

class CameraSimulator {
 public:
  CameraSimulator(const World& world, const Illumination& light, const SimulatorConfig& cfg = {});

  // Renders one frame. `frameSeed` drives all per-frame noise, so the same
  // (world, camera, motion, seed) always gives the same bytes.
  // ycbcr: CV_8UC3 (Y, Cb, Cr). labels: CV_8UC1 or nullptr.
  void render(const Camera& camera, const CameraMotion& motion, uint64_t frameSeed, cv::Mat& ycbcr,
              cv::Mat* labels) const;

  // Slow reference: casts a ray per sub-sample against every surface and lights
  // every sub-sample exactly. Same model, same noise; for tests and benchmarks.
  void renderReference(const Camera& camera, const CameraMotion& motion, uint64_t frameSeed, cv::Mat& ycbcr,
                       cv::Mat* labels) const;

  // The camera actually used for a frame: `camera` with the gait jitter of `motion` applied.
  Camera jitteredCamera(const Camera& camera, const CameraMotion& motion) const;
  // Horizontal motion-blur length in pixels for a motion.
  double blurPixels(const Camera& camera, const CameraMotion& motion) const;

  // Changes the light between frames without rebuilding the scene: the blend
  // (1 - weight) x `from` + weight x `to` (weight in [0, 1]; light adds up, so this is
  // exactly both rigs at those strengths). Costs one pass over the irradiance grids.
  // Copies of this simulator keep their light.
  void setLighting(const Illumination& from, const Illumination& to, double weight);

  const World& world() const { return world_; }
  const SimulatorConfig& config() const { return cfg_; }

 private:
  World world_;
  SimulatorConfig cfg_;
  struct Impl;
  std::shared_ptr<Impl> impl_;  // shared by copies until one of them is relit
};

// Colour-temperature -> linear-RGB multipliers (luminance 1), relative to `whitePoint`
// kelvin which maps to (1,1,1). Planck's law sampled at 610/550/465 nm.
Eigen::Vector3d kelvinToRgb(double kelvin, double whitePoint = 6500);

}  // namespace cp
