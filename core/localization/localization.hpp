// Monte-Carlo localization (particle filter) over the world model: odometry
// motion model with noise proportional to the motion, landmark (bearing +
// distance) and line-point likelihoods, low-variance resampling and a small
// fraction of injected particles for recovery; it notices when it is lost
// (divergence) and recovers by sensor resetting. Parameters: docs/localization.md.
// Deterministic for a seed (own std::mt19937_64, single-threaded).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "chromaplan/localization/sensor_reset.hpp"
#include "chromaplan/perception/observation.hpp"
#include "chromaplan/robot/robot.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

struct ParticleFilterOptions {
  int numParticles = 300;
  // Motion noise (1 sd), slightly above cp::RobotConfig's slip defaults.
  double slipTranslation = 0.10;    // m per m walked
  double slipRotation = 0.12;       // rad per rad turned
  double slipRotPerMetre = 0.06;    // rad of heading drift per m walked
  double floorTranslation = 0.001;  // m per predict() while moving
  double floorRotation = 0.002;     // rad per predict() while moving
  // Slip events: a particle gets a large kick with this probability per metre/radian of motion.
  double kickRatePerMetre = 0.1, kickRatePerRadian = 0.05;
  double kickTranslation = 0.10, kickRotation = 0.25;
  // Observation model.
  double landmarkOutlier = 0.05;  // uniform floor of the per-landmark likelihood (relative to its peak)
  double lineOutlier = 0.25;      // uniform floor of the per-point line likelihood
  double lineTemper = 0.35;       // exponent on the joint line likelihood (points are correlated)
  double edgeTemper = 0.02;       // for carpet-edge points: a gentle cue (measured best of 0.005-0.2)
  double lineMaxDistance = 0.5;   // distance-field cap (m)
  double gridResolution = 0.02;   // distance-field cell (m)
  // Resampling and recovery.
  double resampleThreshold = 0.5;                       // resample when ESS < threshold * N
  double injectFraction = 0.02;                         // of particles replaced at each resampling (baseline)
  double injectSigmaXY = 0.25, injectSigmaTheta = 0.3;  // around the current estimate
  // Adaptive injection (Augmented MCL): short/long-term averages of the per-observation
  // likelihood; when the short one drops below the long one, up to maxInjectFraction of the
  // particles are re-drawn, preferably from the current landmark observations
  // (sensor resetting, Lenser & Veloso 2000), otherwise around the estimate.
  double alphaSlow = 0.05, alphaFast = 0.2;
  double maxInjectFraction = 0.15;
  double minAdaptiveInject = 0.05;  // adaptive injection starts when wFast < (1 - this) * wSlow
  double injectWeight = 0.2;        // weight of an injected particle relative to a resampled one
  double sensorResetSpread = 0.3;
  // estimate(): plain weighted mean while the cloud's sd is below half of these, else the
  // mean of the heaviest mode (mean shift with this radius / angle).
  double modeRadius = 0.35, modeAngle = 0.6;  // rad: spread of the viewing angle around the estimate's
  // Divergence ("lost"): a landmark sighting is explained by a particle when it lies within
  // gateSigma of its prediction. The filter is lost when at most lostExplained of the
  // weight explains the image's landmarks, or the image collapses the effective sample
  // size below lostEss * N, on lostImages consecutive images with landmarks (one image
  // once the filter is suspect: after a blocked contact or failed searches).
  // An image that moves the estimate by more than jumpXY / jumpTheta (the filter switched
  // to another hypothesis) also makes it lost until the new one is confirmed.
  double gateSigma = 6.0;
  double jumpXY = 0.3, jumpTheta = 0.35;
  double lostExplained = 0.05;
  double lostEss = 0.01;
  int lostImages = 3;
  // While lost, every image with landmarks re-draws this fraction of the particles from
  // the poses the recent sightings imply (sensor resetting): lostResetFraction when a pair
  // of landmarks fixes the pose, lostRingFraction when one landmark only gives a ring
  // (most of the old cloud stays, so a false alarm costs little). Recovered once at least
  // recoveredExplained of the weight explains the landmarks on recoveredImages consecutive
  // images and the cloud's sd is below recoveredSpreadXY / recoveredSpreadTheta.
  double lostResetFraction = 0.5, lostRingFraction = 0.1;
  double recoveredExplained = 0.6;
  int recoveredImages = 2;
  double recoveredSpreadXY = 0.12, recoveredSpreadTheta = 0.12;
  // A blocked body: the odometry since the contact overstates the motion. The particles
  // spread by this much (1 sd) and the filter becomes suspect.
  double blockedSpreadXY = 0.08, blockedSpreadTheta = 0.1;
};

struct Particle {
  Pose2 pose;
  double weight = 0;
};

class ParticleFilter {
 public:
  ParticleFilter(const World& world, const ParticleFilterOptions& opt, uint64_t seed);

  // All particles drawn around `start` (Gaussian, sd sigmaXY per axis, sigmaTheta), equal weights.
  void reset(const Pose2& start, double sigmaXY, double sigmaTheta);
  // Spreads the particles uniformly over the carpet with uniform headings (lost robot).
  void relocalize();  // also marks the filter lost
  void predict(const OdometryDelta& odo);
  // Weights the particles by the observations; resamples when the ESS falls below the threshold.
  // Returns false (and changes nothing) if there was nothing usable to weight with.
  bool update(const Observations& obs);

  // Weighted mean (circular mean for theta); for a spread/multi-modal cloud the mean of its heaviest mode.
  Pose2 estimate() const;
  Eigen::Matrix3d covariance() const;  // x, y, theta (theta deviations wrapped about the mean)
  const std::vector<Particle>& particles() const { return particles_; }
  double effectiveSampleSize() const;
  int resampleCount() const { return resamples_; }
  int injectedCount() const { return injected_; }  // particles re-drawn so far (recovery)
  double likelihoodFast() const { return wFast_; }
  double likelihoodSlow() const { return wSlow_; }

  // Divergence and recovery (see ParticleFilterOptions). lost() holds from the image that
  // detected the divergence until the sensor-reset cloud agrees with the landmarks again.
  bool lost() const { return lost_; }
  const std::string& lostReason() const { return lostReason_; }
  int lostEpisodes() const { return lostEpisodes_; }
  int sensorResets() const { return sensorResets_; }  // particles drawn from sightings while lost
  // Weighted fraction of the particles that explained the last image's landmarks (-1: none seen).
  double explainedFraction() const { return explained_; }
  const SightingMemory& sightings() const { return memory_; }
  // The body met something solid: spread the cloud and become suspect.
  void notifyBlocked();
  // The planner doubts the estimate (e.g. repeated failed searches): become suspect.
  void notifySuspect() { suspect_ = true; }
  bool suspect() const { return suspect_; }
  const ParticleFilterOptions& options() const { return opt_; }

  // Distance (m, capped at lineMaxDistance) from a world ground point to the nearest white line / wall base.
  double lineDistance(double x, double y) const;
  // Distance (m, capped likewise) from a world ground point to where the green ends:
  // the carpet's boundary or the base of anything standing on the floor.
  double carpetEdgeDistance(double x, double y) const;
  // Expected bearing/distance of a landmark object from a pose.
  static void predictLandmark(const Eigen::Vector2d& lm, const Pose2& p, double* bearing, double* distance);

 private:
  using Segments = std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>;
  void buildDistanceField(const World& world);
  void fillDistanceGrid(const Segments& segs, std::vector<float>& grid) const;
  double gridDistance(const std::vector<float>& grid, double x, double y) const;
  void resample(const Observations* obs, double injectFraction);
  Pose2 sensorPose(const LandmarkObservation& o, const Pose2& est);
  Pose2 weightedMean(const Pose2* centre, double radius, double angle) const;
  Pose2 computeEstimate() const;
  // `q` (optional): the squared Mahalanobis distance of the best-predicted candidate.
  double landmarkLogLik(const LandmarkObservation& o, const Pose2& p, double* q = nullptr) const;
  void checkDivergence(double explained, double ess, bool landmarks, const Pose2& before);
  void sensorReset();

  ParticleFilterOptions opt_;
  std::mt19937_64 rng_;
  std::vector<Particle> particles_;
  std::vector<Eigen::Vector2d> landmarkPts_;  // per object index
  // Distance field over the carpet.
  double gx0_ = 0, gy0_ = 0;
  int gw_ = 0, gh_ = 0;
  std::vector<float> grid_;      // white lines and wall bases
  std::vector<float> edgeGrid_;  // carpet boundary and the bases of what stands on the floor
  // log((1-eps) exp(-q/2) + eps) tabulated over q = d^2/sigma^2 in [0, kLutMax].
  std::vector<double> lineLut_;
  double lineLogLik(double q) const;
  double halfX_ = 2.5, halfY_ = 1.8;  // carpet half extents, for relocalize()
  bool hasCarpet_ = false;
  int resamples_ = 0, injected_ = 0;
  double wSlow_ = 0, wFast_ = 0;
  SightingMemory memory_;
  bool lost_ = false, suspect_ = false;
  std::string lostReason_;
  int badImages_ = 0, goodImages_ = 0, lostEpisodes_ = 0, sensorResets_ = 0;
  double explained_ = -1;
  // estimate() is asked for several times per frame; the particles change only in
  // reset/relocalize/predict/update, which clear this.
  mutable std::optional<Pose2> estimate_;
};

}  // namespace cp
