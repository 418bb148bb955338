#include "chromaplan/localization/localization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "chromaplan/perception/field_colors.hpp"
#include "chromaplan/perception/recognition.hpp"
#include "chromaplan/util/math.hpp"

namespace cp {

namespace {
constexpr double kLutMax = 40.0;
constexpr int kLutSize = 2048;

double segDist(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 1e-12 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}
}  // namespace

ParticleFilter::ParticleFilter(const World& world, const ParticleFilterOptions& opt, uint64_t seed)
    : opt_(opt), rng_(seed) {
  opt_.numParticles = std::max(1, opt_.numParticles);
  landmarkPts_.resize(world.objects.size());
  for (size_t i = 0; i < world.objects.size(); ++i) landmarkPts_[i] = landmarkPoint(world, static_cast<int>(i));
  buildDistanceField(world);
  const double eps = std::clamp(opt_.lineOutlier, 1e-6, 1.0);
  lineLut_.resize(kLutSize + 2);
  for (int i = 0; i <= kLutSize + 1; ++i) {
    const double q = kLutMax * i / kLutSize;
    lineLut_[i] = std::log((1 - eps) * std::exp(-0.5 * q) + eps);
  }
  reset(world.start, 0.0, 0.0);
}

void ParticleFilter::buildDistanceField(const World& world) {
  const int white = fieldColors(world).line;  // the lines' color (field_colors.hpp)
  Segments lineSegs, edgeSegs;
  halfX_ = world.field.length / 2 + world.field.border;
  halfY_ = world.field.width / 2 + world.field.border;
  for (const PlacedRegion& r : world.placedRegions()) {
    const WorldObject& o = world.objects[r.objectIndex];
    const Eigen::Vector2d c(r.center.x(), r.center.y());
    if (o.kind == ObjectKind::Carpet) {
      // The carpet's extent bounds relocalize() and the grid; its boundary is where the green ends.
      halfX_ = std::max(std::abs(r.u.x()) * r.width, std::abs(r.v.x()) * r.height) / 2;
      halfY_ = std::max(std::abs(r.u.y()) * r.width, std::abs(r.v.y()) * r.height) / 2;
      hasCarpet_ = true;
      const Eigen::Vector2d k[4] = {c + Eigen::Vector2d(-halfX_, -halfY_), c + Eigen::Vector2d(halfX_, -halfY_),
                                    c + Eigen::Vector2d(halfX_, halfY_), c + Eigen::Vector2d(-halfX_, halfY_)};
      for (int i = 0; i < 4; ++i) edgeSegs.emplace_back(k[i], k[(i + 1) % 4]);
      continue;
    }
    const bool vertical = std::abs(r.normal.z()) < 0.7;
    // Whatever stands on the floor also ends the green at its base (goal panels,
    // beacon poles, walls, clutter): the carpet-edge observations see those too.
    if (vertical && r.center.z() - r.height / 2 < 0.03) {
      const Eigen::Vector2d d = r.billboard ? Eigen::Vector2d::Zero() : Eigen::Vector2d(r.u.x(), r.u.y()).normalized();
      edgeSegs.emplace_back(c - d * r.width / 2, c + d * r.width / 2);
    }
    if ((o.kind != ObjectKind::Line && o.kind != ObjectKind::Border) || r.colorIndex != white) continue;
    if (!vertical) {
      // Flat: centre line along the longer in-plane axis.
      const bool alongU = r.width >= r.height;
      const Eigen::Vector3d ax = alongU ? r.u : r.v;
      const double len = alongU ? r.width : r.height;
      const Eigen::Vector2d d(ax.x(), ax.y());
      lineSegs.emplace_back(c - d.normalized() * len / 2, c + d.normalized() * len / 2);
    } else {
      // Vertical (wall): its base along u.
      const Eigen::Vector2d d(r.u.x(), r.u.y());
      lineSegs.emplace_back(c - d.normalized() * r.width / 2, c + d.normalized() * r.width / 2);
    }
  }
  const double res = std::max(0.005, opt_.gridResolution);
  const double margin = 0.3;
  gx0_ = -halfX_ - margin;
  gy0_ = -halfY_ - margin;
  gw_ = static_cast<int>(std::ceil(2 * (halfX_ + margin) / res)) + 1;
  gh_ = static_cast<int>(std::ceil(2 * (halfY_ + margin) / res)) + 1;
  fillDistanceGrid(lineSegs, grid_);
  fillDistanceGrid(edgeSegs, edgeGrid_);
}

void ParticleFilter::fillDistanceGrid(const Segments& segs, std::vector<float>& grid) const {
  const double res = std::max(0.005, opt_.gridResolution);
  grid.assign(static_cast<size_t>(gw_) * gh_, static_cast<float>(opt_.lineMaxDistance));
  // Each segment can only lower the cells within lineMaxDistance of it, so only its
  // expanded bounding box is visited (same minimum as testing every cell against
  // every segment; float rounding is monotone, so min commutes with the cast).
  const double reach = opt_.lineMaxDistance + res;
  for (const auto& s : segs) {
    const auto cell = [&](double v, double v0, int n) {
      return std::clamp(static_cast<int>(std::floor((v - v0) / res)), 0, n - 1);
    };
    const int i0 = cell(std::min(s.first.x(), s.second.x()) - reach, gx0_, gw_);
    const int i1 = cell(std::max(s.first.x(), s.second.x()) + reach, gx0_, gw_) + 1;
    const int j0 = cell(std::min(s.first.y(), s.second.y()) - reach, gy0_, gh_);
    const int j1 = cell(std::max(s.first.y(), s.second.y()) + reach, gy0_, gh_) + 1;
    for (int j = j0; j < std::min(j1 + 1, gh_); ++j)
      for (int i = i0; i < std::min(i1 + 1, gw_); ++i) {
        const Eigen::Vector2d p(gx0_ + i * res, gy0_ + j * res);
        float& g = grid[static_cast<size_t>(j) * gw_ + i];
        g = std::min(g, static_cast<float>(std::min(opt_.lineMaxDistance, segDist(p, s.first, s.second))));
      }
  }
}

double ParticleFilter::gridDistance(const std::vector<float>& grid, double x, double y) const {
  const double res = std::max(0.005, opt_.gridResolution);
  const double fx = (x - gx0_) / res, fy = (y - gy0_) / res;
  if (!(fx >= 0 && fy >= 0 && fx < gw_ - 1 && fy < gh_ - 1)) return opt_.lineMaxDistance;
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double ax = fx - i, ay = fy - j;
  const float* g = &grid[static_cast<size_t>(j) * gw_ + i];
  return (1 - ay) * ((1 - ax) * g[0] + ax * g[1]) + ay * ((1 - ax) * g[gw_] + ax * g[gw_ + 1]);
}

double ParticleFilter::lineDistance(double x, double y) const {
  return gridDistance(grid_, x, y);
}

double ParticleFilter::carpetEdgeDistance(double x, double y) const {
  return hasCarpet_ ? gridDistance(edgeGrid_, x, y) : opt_.lineMaxDistance;
}

double ParticleFilter::lineLogLik(double q) const {
  const double f = q * (kLutSize / kLutMax);
  if (!(f < kLutSize)) return lineLut_[kLutSize];
  const int i = static_cast<int>(f);
  const double a = f - i;
  return (1 - a) * lineLut_[i] + a * lineLut_[i + 1];
}

void ParticleFilter::reset(const Pose2& start, double sigmaXY, double sigmaTheta) {
  estimate_.reset();
  std::normal_distribution<double> n01(0.0, 1.0);
  wSlow_ = wFast_ = 0;
  // The caller states the belief: whatever divergence was seen before no longer applies.
  lost_ = suspect_ = false;
  badImages_ = goodImages_ = 0;
  lostReason_.clear();
  particles_.assign(static_cast<size_t>(opt_.numParticles), Particle{});
  const double w = 1.0 / opt_.numParticles;
  for (auto& p : particles_) {
    p.pose = Pose2{start.x + sigmaXY * n01(rng_), start.y + sigmaXY * n01(rng_),
                   wrapAngle(start.theta + sigmaTheta * n01(rng_))};
    p.weight = w;
  }
}

void ParticleFilter::relocalize() {
  estimate_.reset();
  std::uniform_real_distribution<double> ux(-halfX_, halfX_), uy(-halfY_, halfY_), ut(-kPi, kPi);
  wSlow_ = wFast_ = 0;
  // No belief at all: lost until the landmarks agree on one pose.
  if (!lost_) ++lostEpisodes_;
  lost_ = true;
  goodImages_ = 0;
  lostReason_ = "the particles were spread over the carpet";
  const double w = 1.0 / opt_.numParticles;
  for (auto& p : particles_) {
    p.pose = Pose2{ux(rng_), uy(rng_), ut(rng_)};
    p.weight = w;
  }
}

void ParticleFilter::predict(const OdometryDelta& odo) {
  estimate_.reset();
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double trans = std::hypot(odo.dx, odo.dy), rot = std::abs(odo.dtheta);
  const bool moving = trans > 1e-9 || rot > 1e-9;
  if (!moving) return;  // standing still: the robot does not slip
  memory_.move(odo);
  const double st = opt_.slipTranslation * trans + opt_.floorTranslation;
  const double sr = opt_.slipRotation * rot + opt_.slipRotPerMetre * trans + opt_.floorRotation;
  const double pKick = opt_.kickRatePerMetre * trans + opt_.kickRatePerRadian * rot;
  for (auto& p : particles_) {
    OdometryDelta d = odo;
    d.dx += st * n01(rng_);
    d.dy += st * n01(rng_);
    d.dtheta += sr * n01(rng_);
    if (u01(rng_) < pKick) {
      d.dx += opt_.kickTranslation * n01(rng_);
      d.dy += opt_.kickTranslation * n01(rng_);
      d.dtheta += opt_.kickRotation * n01(rng_);
    }
    p.pose = compose(p.pose, d);
  }
}

void ParticleFilter::predictLandmark(const Eigen::Vector2d& lm, const Pose2& p, double* bearing, double* distance) {
  const double dx = lm.x() - p.x, dy = lm.y() - p.y;
  *distance = std::hypot(dx, dy);
  *bearing = wrapAngle(std::atan2(dy, dx) - p.theta);
}

double ParticleFilter::landmarkLogLik(const LandmarkObservation& o, const Pose2& p, double* q) const {
  const double sb = std::max(1e-3, o.sigmaBearing), sd = std::max(1e-3, o.sigmaDistance);
  const double eps = opt_.landmarkOutlier;
  double bestQ = std::numeric_limits<double>::infinity();
  auto one = [&](int obj) {
    if (obj < 0 || obj >= static_cast<int>(landmarkPts_.size())) return;
    double b, d;
    predictLandmark(landmarkPts_[obj], p, &b, &d);
    const double eb = wrapAngle(o.bearing - b) / sb, ed = (o.distance - d) / sd;
    bestQ = std::min(bestQ, eb * eb + ed * ed);
  };
  if (o.objectIndex >= 0)
    one(o.objectIndex);
  else
    for (int c : o.candidates) one(c);  // ambiguous: the best-predicted candidate
  if (q) *q = bestQ;
  return std::log((1 - eps) * std::exp(-0.5 * bestQ) + eps);
}

bool ParticleFilter::update(const Observations& obs) {
  const Pose2 before = estimate();
  estimate_.reset();
  std::vector<const LandmarkObservation*> lms;
  for (const auto& o : obs.landmarks)
    if (o.objectIndex >= 0 || !o.candidates.empty()) lms.push_back(&o);
  const auto& pts = obs.lines.points;
  static const std::vector<Eigen::Vector2d> kNone;
  const auto& edge = hasCarpet_ ? obs.carpetEdge.points : kNone;
  if (lms.empty() && pts.empty() && edge.empty()) return false;

  std::vector<double> ptInvSigma2(pts.size()), edgeInvSigma2(edge.size());
  for (size_t k = 0; k < pts.size(); ++k) {
    const double s = std::max(1e-3, obs.lines.sigma(pts[k]));
    ptInvSigma2[k] = 1.0 / (s * s);
  }
  for (size_t k = 0; k < edge.size(); ++k) {
    const double s = std::max(1e-3, obs.carpetEdge.sigma(edge[k]));
    edgeInvSigma2[k] = 1.0 / (s * s);
  }
  std::vector<double> lw(particles_.size()), lik(particles_.size());
  std::vector<char> explainedBy(particles_.size(), 0);
  // Per landmark: the prior weight of the particles that explain it.
  std::vector<double> lmExplained(lms.size(), 0.0);
  const double gate2 = opt_.gateSigma * opt_.gateSigma;
  // A real robot often sees one landmark it cannot place (a misread or clipped far goal, an
  // ambiguous beacon): in an image of three or more, a particle that explains all but one
  // of them still explains the image.
  const size_t allowedMisses = lms.size() >= 3 ? 1 : 0;
  double maxLw = -1e300;
  for (size_t i = 0; i < particles_.size(); ++i) {
    const Pose2& p = particles_[i].pose;
    double ll = 0;
    size_t misses = 0;
    for (size_t k = 0; k < lms.size(); ++k) {
      double q = 0;
      ll += landmarkLogLik(*lms[k], p, &q);
      if (q <= gate2)
        lmExplained[k] += particles_[i].weight;
      else
        ++misses;
    }
    explainedBy[i] = misses <= allowedMisses;
    // Ground points in the robot frame, scored against a distance field at this pose (its
    // rotation once per particle: line and carpet-edge points share it).
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    auto pointsLogLik = [&](const std::vector<Eigen::Vector2d>& q, const std::vector<double>& invSigma2,
                            const std::vector<float>& field) {
      double sum = 0;
      for (size_t k = 0; k < q.size(); ++k) {
        const double d = gridDistance(field, p.x + c * q[k].x() - s * q[k].y(), p.y + s * q[k].x() + c * q[k].y());
        sum += lineLogLik(d * d * invSigma2[k]);
      }
      return sum;
    };
    if (!pts.empty()) ll += opt_.lineTemper * pointsLogLik(pts, ptInvSigma2, grid_);
    if (!edge.empty()) ll += opt_.edgeTemper * pointsLogLik(edge, edgeInvSigma2, edgeGrid_);
    // The robot cannot stand beyond the walls: a pose off the carpet explains nothing.
    if (std::abs(p.x) > halfX_ - 0.05 || std::abs(p.y) > halfY_ - 0.05) ll -= 20;
    lw[i] = std::log(std::max(1e-300, particles_[i].weight)) + ll;
    lik[i] = ll;
    maxLw = std::max(maxLw, lw[i]);
  }
  // Mean per-observation likelihood under the prior belief, in (outlier floor, 1].
  const double nTerms = std::max(1e-9, lms.size() + opt_.lineTemper * pts.size() + opt_.edgeTemper * edge.size());
  double avg = 0, explained = 0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    avg += particles_[i].weight * std::exp(lik[i] / nTerms);
    explained += explainedBy[i] ? particles_[i].weight : 0.0;
  }
  double sum = 0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    particles_[i].weight = std::exp(lw[i] - maxLw);
    sum += particles_[i].weight;
  }
  for (auto& p : particles_) p.weight /= sum;

  if (wSlow_ <= 0) wSlow_ = wFast_ = avg;
  wSlow_ += opt_.alphaSlow * (avg - wSlow_);
  wFast_ += opt_.alphaFast * (avg - wFast_);
  // A landmark the weight that explains this image does not explain is an outlier: it must
  // not seed the sensor reset's pairs and rings.
  std::vector<bool> outlier(obs.landmarks.size(), false);
  if (explained >= opt_.recoveredExplained)
    for (size_t k = 0; k < lms.size(); ++k)
      if (lmExplained[k] <= opt_.lostExplained) outlier[static_cast<size_t>(lms[k] - obs.landmarks.data())] = true;
  memory_.add(obs, outlier);
  checkDivergence(explained, effectiveSampleSize(), !lms.empty(), before);
  if (lost_ && !lms.empty()) {
    sensorReset();
    return true;
  }
  const double adaptive = std::min(opt_.maxInjectFraction, std::max(0.0, 1.0 - wFast_ / std::max(1e-12, wSlow_)));
  if (adaptive >= opt_.minAdaptiveInject)
    resample(&obs, adaptive);
  else if (effectiveSampleSize() < opt_.resampleThreshold * particles_.size())
    resample(&obs, opt_.injectFraction);
  return true;
}

void ParticleFilter::checkDivergence(double explained, double ess, bool landmarks, const Pose2& before) {
  explained_ = landmarks ? explained : -1;
  if (!landmarks) return;  // lines alone are ambiguous (the field is symmetric): no verdict
  if (!lost_) {
    const bool unexplained = explained <= opt_.lostExplained;
    const bool collapsed = ess < opt_.lostEss * particles_.size() && explained < 2 * opt_.lostExplained;
    // The resampling and injection that follow this image are what moves the estimate;
    // the weights alone already show where it goes.
    const Pose2 after = computeEstimate();
    const bool jumped = std::hypot(after.x - before.x, after.y - before.y) > opt_.jumpXY ||
                        std::abs(wrapAngle(after.theta - before.theta)) > opt_.jumpTheta;
    badImages_ = unexplained || collapsed ? badImages_ + 1 : 0;
    if (jumped || badImages_ >= (suspect_ ? 1 : std::max(1, opt_.lostImages))) {
      lost_ = true;
      ++lostEpisodes_;
      lostReason_ = std::string(jumped        ? "the estimate jumped to another hypothesis"
                                : unexplained ? "the landmarks are unexplained by the particles"
                                              : "the effective sample size collapsed") +
                    (suspect_ ? " (after a contact or failed searches)" : "");
      goodImages_ = 0;
    } else if (!unexplained && !collapsed && explained >= opt_.recoveredExplained) {
      suspect_ = false;  // the landmarks confirm the estimate
    }
    return;
  }
  const Eigen::Matrix3d c = covariance();
  const bool tight =
      c(0, 0) + c(1, 1) < std::pow(opt_.recoveredSpreadXY, 2) && c(2, 2) < std::pow(opt_.recoveredSpreadTheta, 2);
  goodImages_ = explained >= opt_.recoveredExplained && tight ? goodImages_ + 1 : 0;
  if (goodImages_ >= std::max(1, opt_.recoveredImages)) {
    lost_ = suspect_ = false;
    badImages_ = 0;
    lostReason_.clear();
  }
}

void ParticleFilter::sensorReset() {
  // Resample by the weights (the sighting-implied particles of earlier images that the
  // landmarks confirm survive), then re-draw a fraction from the poses the sightings imply.
  resample(nullptr, 0.0);
  const size_t n = particles_.size();
  const SensorResetBounds bounds{halfX_, halfY_, 0.1};
  std::vector<Pose2> poses = drawSensorPoses(memory_.sightings(), landmarkPts_,
                                             static_cast<int>(std::floor(opt_.lostResetFraction * n)), bounds, rng_,
                                             /*pairsOnly=*/true);
  if (poses.empty())
    poses = drawSensorPoses(memory_.sightings(), landmarkPts_, static_cast<int>(std::floor(opt_.lostRingFraction * n)),
                            bounds, rng_);
  if (poses.empty()) return;
  // When most of the weight explained this image (explained_, set by checkDivergence), the
  // drawn poses enter down-weighted (injectWeight, as injected particles do): the next image
  // that confirms one makes it take over, but until then the estimate stays with the
  // particles the landmarks confirmed. At full weight, half of the cloud re-drawn from every
  // pair hypothesis (each association of an ambiguous beacon, far sightings with metres of
  // distance noise) dragged the estimate onto wrong draws on every image while lost. When
  // the weight does not explain the image (after a kidnap, relocalize()), they enter at full
  // weight: down-weighted there, a planned run relocalized 22 times instead of 3.
  const bool confirmed = explained_ >= opt_.recoveredExplained;
  for (auto& p : particles_) p.weight = 1.0;
  const size_t stride = std::max<size_t>(1, n / poses.size());
  for (size_t k = 0; k < poses.size() && k * stride < n; ++k) {
    particles_[k * stride].pose = poses[k];
    particles_[k * stride].weight = confirmed ? opt_.injectWeight : 1.0;
  }
  double sum = 0;
  for (const auto& p : particles_) sum += p.weight;
  for (auto& p : particles_) p.weight /= sum;
  sensorResets_ += static_cast<int>(poses.size());
  estimate_.reset();
}

void ParticleFilter::notifyBlocked() {
  estimate_.reset();
  std::normal_distribution<double> n01(0.0, 1.0);
  for (auto& p : particles_) {
    p.pose.x += opt_.blockedSpreadXY * n01(rng_);
    p.pose.y += opt_.blockedSpreadXY * n01(rng_);
    p.pose.theta = wrapAngle(p.pose.theta + opt_.blockedSpreadTheta * n01(rng_));
  }
  suspect_ = true;
}

double ParticleFilter::effectiveSampleSize() const {
  double s2 = 0;
  for (const auto& p : particles_) s2 += p.weight * p.weight;
  return s2 > 0 ? 1.0 / s2 : 0.0;
}

Pose2 ParticleFilter::sensorPose(const LandmarkObservation& o, const Pose2& est) {
  std::normal_distribution<double> n01(0.0, 1.0);
  // The candidate best explaining the observation from the estimate.
  int obj = o.objectIndex;
  if (obj < 0) {
    double best = -1;
    for (int c : o.candidates) {
      if (c < 0 || c >= static_cast<int>(landmarkPts_.size())) continue;
      double b, d;
      predictLandmark(landmarkPts_[c], est, &b, &d);
      const double eb = wrapAngle(o.bearing - b) / std::max(1e-3, o.sigmaBearing);
      const double ed = (o.distance - d) / std::max(1e-3, o.sigmaDistance);
      const double l = std::exp(-0.5 * (eb * eb + ed * ed));
      if (l > best) {
        best = l;
        obj = c;
      }
    }
  }
  const Eigen::Vector2d lm = landmarkPts_[obj];
  const double phi = std::atan2(est.y - lm.y(), est.x - lm.x()) + opt_.sensorResetSpread * n01(rng_);
  const double d = std::max(0.05, o.distance + o.sigmaDistance * n01(rng_));
  Pose2 p{lm.x() + d * std::cos(phi), lm.y() + d * std::sin(phi), 0};
  p.theta = wrapAngle(std::atan2(lm.y() - p.y, lm.x() - p.x) - o.bearing - o.sigmaBearing * n01(rng_));
  // A reset pose off the carpet is impossible: keep the robot inside, where the sighting also holds.
  p.x = std::clamp(p.x, -halfX_ + 0.1, halfX_ - 0.1);
  p.y = std::clamp(p.y, -halfY_ + 0.1, halfY_ - 0.1);
  return p;
}

void ParticleFilter::resample(const Observations* obs, double injectFraction) {
  const size_t n = particles_.size();
  const Pose2 est = estimate();
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> n01(0.0, 1.0);
  // Low-variance (systematic) resampling.
  std::vector<Particle> out(n);
  const double step = 1.0 / n;
  double r = u01(rng_) * step, c = particles_[0].weight;
  size_t i = 0;
  for (size_t m = 0; m < n; ++m) {
    const double u = r + m * step;
    while (u > c && i + 1 < n) c += particles_[++i].weight;
    out[m].pose = particles_[i].pose;
    out[m].weight = step;
  }
  // Recovery: replace a few particles (evenly spaced indices, so no bias) by draws from the
  // landmark observations (sensor resetting) or, without landmarks, around the estimate.
  std::vector<const LandmarkObservation*> lms;
  if (obs)
    for (const auto& o : obs->landmarks)
      if ((o.objectIndex >= 0 || !o.candidates.empty()) && o.sigmaDistance < 0.5 * o.distance + 0.2) lms.push_back(&o);
  const size_t nInject = static_cast<size_t>(std::floor(injectFraction * n));
  for (size_t k = 0; k < nInject; ++k) {
    const size_t stride = n / nInject;
    Particle& p = out[std::min(n - 1, k * stride + stride / 2)];
    if (!lms.empty() && k % 4 != 3) {
      p.pose = sensorPose(*lms[k % lms.size()], est);
    } else {
      p.pose = Pose2{est.x + opt_.injectSigmaXY * n01(rng_), est.y + opt_.injectSigmaXY * n01(rng_),
                     wrapAngle(est.theta + opt_.injectSigmaTheta * n01(rng_))};
    }
    // Down-weighted until an observation confirms it, so injection does not drag the estimate.
    p.weight = step * opt_.injectWeight;
  }
  injected_ += static_cast<int>(nInject);
  if (nInject > 0) {
    double sum = 0;
    for (const auto& p : out) sum += p.weight;
    for (auto& p : out) p.weight /= sum;
  }
  particles_.swap(out);
  estimate_.reset();
  ++resamples_;
}

Pose2 ParticleFilter::weightedMean(const Pose2* centre, double radius, double angle) const {
  double sx = 0, sy = 0, sc = 0, ss = 0, sw = 0;
  for (const auto& p : particles_) {
    if (centre && (std::hypot(p.pose.x - centre->x, p.pose.y - centre->y) > radius ||
                   std::abs(wrapAngle(p.pose.theta - centre->theta)) > angle))
      continue;
    sx += p.weight * p.pose.x;
    sy += p.weight * p.pose.y;
    sc += p.weight * std::cos(p.pose.theta);
    ss += p.weight * std::sin(p.pose.theta);
    sw += p.weight;
  }
  if (sw <= 0) return centre ? *centre : Pose2{};
  return Pose2{sx / sw, sy / sw, std::atan2(ss, sc)};
}

Pose2 ParticleFilter::estimate() const {
  if (!estimate_) estimate_ = computeEstimate();
  return *estimate_;
}

Pose2 ParticleFilter::computeEstimate() const {
  const Pose2 mean = weightedMean(nullptr, 0, 0);
  // A concentrated cloud: the plain weighted mean.
  double vxy = 0, vth = 0;
  for (const auto& p : particles_) {
    vxy += p.weight * (std::pow(p.pose.x - mean.x, 2) + std::pow(p.pose.y - mean.y, 2));
    vth += p.weight * std::pow(wrapAngle(p.pose.theta - mean.theta), 2);
  }
  if (vxy < std::pow(opt_.modeRadius / 2, 2) && vth < std::pow(opt_.modeAngle / 2, 2)) return mean;
  // A spread or multi-modal cloud (after a slip, an injection or relocalize()): mean shift from
  // the weighted mean (first with a wide, then with the nominal kernel) so the estimate is a pose
  // the particles support rather than an average between modes.
  const double cxy = opt_.modeRadius, cth = opt_.modeAngle;
  Pose2 c = mean;
  for (int it = 0; it < 3; ++it) c = weightedMean(&c, 2 * cxy, 2 * cth);
  for (int it = 0; it < 6; ++it) c = weightedMean(&c, cxy, cth);
  return c;
}

Eigen::Matrix3d ParticleFilter::covariance() const {
  const Pose2 m = estimate();
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  double sw = 0;
  for (const auto& p : particles_) {
    const Eigen::Vector3d d(p.pose.x - m.x, p.pose.y - m.y, wrapAngle(p.pose.theta - m.theta));
    C += p.weight * d * d.transpose();
    sw += p.weight;
  }
  return sw > 0 ? Eigen::Matrix3d(C / sw) : C;
}

}  // namespace cp
