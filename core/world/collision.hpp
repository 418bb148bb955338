// The robot's body against the solid world: walls, goals, beacons, the ball,
// furniture and clutter stop it; lines and the carpet (flat regions) do not.
// A blocked body slides along what it touched, slowed by friction, or stops,
// while the legs go on reporting the commanded motion as odometry: exactly how
// a real robot pushing against a wall gets lost.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "chromaplan/world/world.hpp"

namespace cp {

// Liang-Barsky: clips the segment a-b to the box |x| <= hx, |y| <= hy in place;
// false (a, b unchanged) if no part of it is inside.
bool clipSegmentToBox(Eigen::Vector2d& a, Eigen::Vector2d& b, double hx, double hy);

struct BodyShape {
  double length = 0.32, width = 0.18;  // metres; the ERS-7's footprint, centred on the pose
  // Fraction of the along-surface motion lost while sliding on a contact (0: frictionless, 1: stops dead).
  double friction = 0.5;
};

class BodyCollider {
 public:
  BodyCollider(const World& world, const BodyShape& body);

  // True if the body at `pose` overlaps anything solid.
  bool collides(const Pose2& pose) const;

  struct Move {
    Pose2 pose;
    bool blocked = false;  // the motion was cut short by contact
  };
  // Moves the body from `from` towards `to` as far as solid things allow. Long moves
  // (slip events) are checked in steps of at most 2 cm, so nothing is jumped over. A body
  // that already overlaps something (a start pose placed too close) may move freely
  // until it is clear.
  Move move(const Pose2& from, const Pose2& to) const;

  size_t solidCount() const { return segments_.size() + discs_.size(); }

 private:
  struct Segment {
    Eigen::Vector2d a, b;
  };
  struct Disc {
    Eigen::Vector2d c;
    double r;
  };
  // Unit tangent of the contact surface nearest to the body at `pose`.
  Eigen::Vector2d contactTangent(const Pose2& pose) const;
  Move step(const Pose2& from, const Pose2& to) const;

  BodyShape body_;
  std::vector<Segment> segments_;
  std::vector<Disc> discs_;
};

}  // namespace cp
