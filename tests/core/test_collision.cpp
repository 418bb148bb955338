// The solid world: the robot's body stops at walls, goals and beacons (or slides
// along them), the legs keep reporting odometry, and a walk that touches
// nothing is exactly what it was before bodies were solid.
#include <gtest/gtest.h>

#include <cmath>

#include "chromaplan/stream/sim_source.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/collision.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

cp::World defaultWorld() {
  return cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

cp::SimSourceConfig blind(bool solid) {
  cp::SimSourceConfig c;
  c.solidWorld = solid;
  c.seed = 7;
  return c;
}

// Walks with `cmd` for `seconds` of robot time without rendering; returns the source.
void walk(cp::SimSource& src, const cp::WalkCommand& cmd, double seconds) {
  src.setRenderImage(false);
  src.command(cmd);
  cp::Frame f;
  for (int i = 0; i < static_cast<int>(seconds * 30); ++i) src.next(f);
}

TEST(Collision, ARobotDrivenAtAWallNeverCrossesItAndOdometryRunsOn) {
  cp::World w = defaultWorld();
  const double wallX = w.field.length / 2 + w.field.border;  // the east wall's plane
  w.start = {wallX - 1.0, 0.3, 0};                           // facing it, 1 m away
  cp::SimSource src(w, blind(true));
  cp::WalkCommand forward;
  forward.forward = 0.3;
  double maxX = -1e9;
  src.setRenderImage(false);
  src.command(forward);
  cp::Frame f;
  for (int i = 0; i < 30 * 20; ++i) {
    src.next(f);
    maxX = std::max(maxX, f.truePose->x);
    // No corner of the body may pass the wall.
    const auto& p = *f.truePose;
    const double reach = 0.16 * std::abs(std::cos(p.theta)) + 0.09 * std::abs(std::sin(p.theta));
    ASSERT_LE(p.x + reach, wallX + 1e-9) << "frame " << i;
  }
  EXPECT_GT(maxX, wallX - 0.25);  // it did reach the wall
  EXPECT_TRUE(src.robot().blocked());
  EXPECT_GE(src.robot().blockedEvents(), 1);
  // 20 s at 0.3 m/s is 6 m of odometry; the body moved less than 1 m.
  EXPECT_GT(f.odometryPose.x - f.truePose->x, 4.0);
}

TEST(Collision, WithoutSolidWallsTheSameWalkLeavesTheField) {
  cp::World w = defaultWorld();
  const double wallX = w.field.length / 2 + w.field.border;
  w.start = {wallX - 1.0, 0.3, 0};
  cp::SimSource src(w, blind(false));
  cp::WalkCommand forward;
  forward.forward = 0.3;
  walk(src, forward, 20);
  EXPECT_GT(src.robot().truePose().x, wallX + 1.0);  // the old ghost: the test above can fail
}

TEST(Collision, ADiagonalPushSlidesAlongTheWall) {
  cp::World w = defaultWorld();
  const double wallY = w.field.width / 2 + w.field.border;
  w.start = {-1.0, wallY - 0.5, 60 * cp::kDegToRad};
  cp::SimSource src(w, blind(true));
  cp::WalkCommand cmd;
  cmd.forward = 0.3;
  walk(src, cmd, 10);
  const auto p = src.robot().truePose();
  EXPECT_LT(p.y, wallY);
  EXPECT_GT(p.x, -1.0 + 0.6);  // it kept moving along +x while pressed against the north wall
  EXPECT_TRUE(src.robot().blocked());
}

TEST(Collision, BeaconsAndGoalsAreSolid) {
  const cp::World w = defaultWorld();
  cp::BodyCollider c(w, cp::BodyShape{});
  for (size_t i = 0; i < w.objects.size(); ++i) {
    const auto& o = w.objects[i];
    if (o.kind != cp::ObjectKind::Beacon && o.kind != cp::ObjectKind::Goal) continue;
    const auto placed = w.place(static_cast<int>(i), 0);
    EXPECT_TRUE(c.collides({placed.center.x(), placed.center.y(), 0})) << o.id;
  }
  EXPECT_FALSE(c.collides({0, 0, 0}));  // the centre circle is painted, not solid
  EXPECT_FALSE(c.collides(w.start));    // the bundled start is clear
}

TEST(Collision, AWalkThatTouchesNothingIsBitIdenticalToTheUnconstrainedOne) {
  const cp::World w = defaultWorld();
  cp::SimSource solid(w, blind(true)), ghost(w, blind(false));
  cp::WalkCommand cmd;
  cmd.forward = 0.2;
  cmd.turn = 0.3;
  cmd.headTarget.pan = 0.4;
  cp::Frame a, b;
  for (int i = 0; i < 90; ++i) {
    solid.command(cmd);
    ghost.command(cmd);
    ASSERT_TRUE(solid.next(a));
    ASSERT_TRUE(ghost.next(b));
    ASSERT_EQ(a.truePose->x, b.truePose->x) << i;
    ASSERT_EQ(a.truePose->y, b.truePose->y) << i;
    ASSERT_EQ(a.truePose->theta, b.truePose->theta) << i;
    ASSERT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0) << i;
  }
  EXPECT_EQ(solid.robot().blockedEvents(), 0);
}

}  // namespace
