#include "chromaplan/localization/sensor_reset.hpp"

#include <algorithm>
#include <cmath>

#include "chromaplan/util/math.hpp"

namespace cp {

namespace {

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// The sighting's point with its measurement noise: along the ray (distance) and across it (bearing).
Eigen::Vector2d drawPoint(const LandmarkSighting& s, std::normal_distribution<double>& n01, std::mt19937_64& rng) {
  const Eigen::Vector2d across(-s.ray.y(), s.ray.x());
  return s.point + s.ray * (s.sigmaAlong * n01(rng)) + across * (s.sigmaAcross * n01(rng));
}

struct PairHypothesis {
  int i, j;  // sightings
  int a, b;  // their objects
};

}  // namespace

void SightingMemory::add(const Observations& obs, const std::vector<bool>& ignore) {
  for (auto& s : sightings_) ++s.age;
  for (size_t i = 0; i < obs.landmarks.size(); ++i) {
    const LandmarkObservation& o = obs.landmarks[i];
    if ((i < ignore.size() && ignore[i]) || (o.objectIndex < 0 && o.candidates.empty())) continue;
    // A clipped object's distance is only a bound: it cannot place the robot.
    if (!(o.sigmaDistance < 0.5 * o.distance + 0.2)) continue;
    LandmarkSighting s;
    s.ray = Eigen::Vector2d(std::cos(o.bearing), std::sin(o.bearing));
    s.point = s.ray * o.distance;
    s.sigmaAlong = o.sigmaDistance;
    s.sigmaAcross = o.distance * o.sigmaBearing;
    s.objects = o.objectIndex >= 0 ? std::vector<int>{o.objectIndex} : o.candidates;
    sightings_.erase(std::remove_if(sightings_.begin(), sightings_.end(),
                                    [&](const LandmarkSighting& k) { return k.objects == s.objects; }),
                     sightings_.end());
    sightings_.push_back(s);
  }
  sightings_.erase(std::remove_if(sightings_.begin(), sightings_.end(),
                                  [](const LandmarkSighting& k) {
                                    return k.age > kMaxAge || k.moved > kMaxMoved || k.turned > kMaxTurned;
                                  }),
                   sightings_.end());
}

void SightingMemory::move(const OdometryDelta& odo) {
  const Eigen::Vector2d t(odo.dx, odo.dy);
  for (auto& s : sightings_) {
    s.point = rotate(s.point - t, -odo.dtheta);
    s.ray = rotate(s.ray, -odo.dtheta);
    s.moved += t.norm();
    s.turned += std::abs(odo.dtheta);
  }
}

int SightingMemory::distinct() const {
  return static_cast<int>(sightings_.size());  // add() keeps one sighting per object (or candidate set)
}

std::vector<Pose2> drawSensorPoses(const std::vector<LandmarkSighting>& sightings,
                                   const std::vector<Eigen::Vector2d>& landmarkPoints, int n,
                                   const SensorResetBounds& bounds, std::mt19937_64& rng, bool pairsOnly) {
  std::vector<Pose2> out;
  if (sightings.empty() || n <= 0) return out;
  std::normal_distribution<double> n01(0.0, 1.0);
  std::uniform_real_distribution<double> uAngle(-kPi, kPi);
  const auto valid = [&](int obj) { return obj >= 0 && obj < static_cast<int>(landmarkPoints.size()); };
  const auto inside = [&](const Pose2& p) {
    return std::abs(p.x) <= bounds.halfX - bounds.margin && std::abs(p.y) <= bounds.halfY - bounds.margin;
  };

  // Pairs whose observed separation agrees with the world's: each fixes a pose.
  std::vector<PairHypothesis> pairs;
  for (size_t i = 0; i < sightings.size(); ++i)
    for (size_t j = i + 1; j < sightings.size(); ++j) {
      const LandmarkSighting &si = sightings[i], &sj = sightings[j];
      const double observed = (sj.point - si.point).norm();
      const double sigma = std::hypot(std::max(si.sigmaAlong, si.sigmaAcross), std::max(sj.sigmaAlong, sj.sigmaAcross));
      for (int a : si.objects)
        for (int b : sj.objects) {
          if (a == b || !valid(a) || !valid(b)) continue;
          const double world = (landmarkPoints[b] - landmarkPoints[a]).norm();
          // Too close together, the pair's direction (the heading) is poorly defined.
          if (world < 0.4 || std::abs(world - observed) > 2.5 * sigma + 0.05) continue;
          pairs.push_back({static_cast<int>(i), static_cast<int>(j), a, b});
        }
    }
  if (!pairs.empty()) {
    for (int k = 0, tries = 0; static_cast<int>(out.size()) < n && tries < 4 * n; ++tries, ++k) {
      const PairHypothesis& h = pairs[k % pairs.size()];
      const Eigen::Vector2d pa = drawPoint(sightings[h.i], n01, rng), pb = drawPoint(sightings[h.j], n01, rng);
      const Eigen::Vector2d &wa = landmarkPoints[h.a], &wb = landmarkPoints[h.b];
      const Eigen::Vector2d dw = wb - wa, dp = pb - pa;
      const double theta = wrapAngle(std::atan2(dw.y(), dw.x()) - std::atan2(dp.y(), dp.x()));
      const Eigen::Vector2d t = 0.5 * (wa + wb) - rotate(0.5 * (pa + pb), theta);
      const Pose2 p{t.x(), t.y(), theta};
      if (inside(p)) out.push_back(p);
    }
    if (!out.empty() || pairsOnly) return out;
  }
  if (pairsOnly) return out;
  // One landmark: anywhere on the ring at the measured distance, heading from the bearing.
  for (int k = 0, tries = 0; static_cast<int>(out.size()) < n && tries < 4 * n; ++tries, ++k) {
    const LandmarkSighting& s = sightings[k % sightings.size()];
    const int obj = s.objects[(k / sightings.size()) % s.objects.size()];
    if (!valid(obj)) continue;
    const Eigen::Vector2d q = drawPoint(s, n01, rng);
    const double phi = uAngle(rng), d = std::max(0.05, q.norm());
    const Eigen::Vector2d& lm = landmarkPoints[obj];
    Pose2 p{lm.x() + d * std::cos(phi), lm.y() + d * std::sin(phi), 0};
    p.theta = wrapAngle(std::atan2(lm.y() - p.y, lm.x() - p.x) - std::atan2(q.y(), q.x()));
    if (inside(p)) out.push_back(p);
  }
  return out;
}

}  // namespace cp
