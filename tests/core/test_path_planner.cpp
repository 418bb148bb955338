// RequiredMotion: A* paths keep the robot's radius from landmark footprints
// (goal panels, beacons) and are straight when nothing is in the way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "chromaplan/plan/path_planner.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {

cp::World defaultWorld() {
  return cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}

double pointSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Ground footprints of the upright landmark regions, computed here from the world
// independently of the planner: segments for panels, discs for beacon bands.
struct Footprints {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segs;
  std::vector<std::pair<Eigen::Vector2d, double>> discs;
  double distance(const Eigen::Vector2d& p) const {
    double d = 1e9;
    for (const auto& s : segs) d = std::min(d, pointSegment(p, s.first, s.second));
    for (const auto& c : discs) d = std::min(d, (p - c.first).norm() - c.second);
    return d;
  }
};

Footprints footprints(const cp::World& w) {
  Footprints f;
  for (const auto& r : w.placedRegions()) {
    if (!w.objects[r.objectIndex].landmark() || std::abs(r.normal.z()) > 0.7) continue;
    if (r.billboard) {
      f.discs.push_back({r.center.head<2>(), r.width / 2});
    } else {
      const Eigen::Vector2d c = r.center.head<2>(), u = r.u.head<2>() * r.width / 2;
      f.segs.push_back({c - u, c + u});
    }
  }
  return f;
}

// Smallest clearance along the path, sampled every 5 mm.
double minClearance(const std::vector<Eigen::Vector2d>& path, const Footprints& f) {
  double m = 1e9;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = (path[i + 1] - path[i]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.005)));
    for (int k = 0; k <= n; ++k) m = std::min(m, f.distance(path[i] + (path[i + 1] - path[i]) * (double(k) / n)));
  }
  return m;
}

TEST(PathPlanner, PathsAroundGoalsAndBeaconsKeepTheRobotRadius) {
  const cp::World w = defaultWorld();
  const cp::PathPlannerOptions opt;
  const cp::PathPlanner pp(w, opt);
  const Footprints f = footprints(w);
  ASSERT_GE(f.segs.size(), 6u);
  ASSERT_GE(f.discs.size(), 4u);
  const double eps = opt.cell * 0.75;  // grid discretisation
  struct Case {
    Eigen::Vector2d from, to;
    const char* what;
  };
  const std::vector<Case> cases = {
      {{2.30, 0.9}, {2.30, -0.9}, "across the yellow goal mouth"},
      {{-2.30, -0.9}, {-2.30, 0.9}, "across the blue goal mouth"},
      {{0.5, 1.55}, {1.7, 1.55}, "past the pink/yellow beacon along the line"},
      {{-1.7, -1.55}, {-0.5, -1.55}, "past the blue/pink beacon along the line"},
      {{-1.8, 1.2}, {1.8, -1.2}, "diagonal across the field"},
      {{1.9, 1.5}, {1.9, -1.5}, "behind the penalty area"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    ASSERT_TRUE(pp.free(c.from));
    ASSERT_TRUE(pp.free(c.to));
    const auto path = pp.plan(c.from, c.to);
    ASSERT_GE(path.size(), 2u) << "no path";
    EXPECT_LT((path.front() - c.from).norm(), 1e-6);
    EXPECT_LT((path.back() - c.to).norm(), 1e-6);
    const double clear = minClearance(path, f);
    EXPECT_GE(clear, opt.robotRadius - eps) << "path comes within " << clear << " m of a landmark";
    for (size_t i = 0; i + 1 < path.size(); ++i) EXPECT_TRUE(pp.segmentFree(path[i], path[i + 1])) << "segment " << i;
    EXPECT_GE(pp.pathLength(path), (c.to - c.from).norm() - 1e-9);
    EXPECT_LT(pp.pathLength(path), 1.6 * (c.to - c.from).norm() + 0.5) << "detour far too long";
  }
  // The direct segment of the blocked cases is not free: the planner had to go around.
  EXPECT_FALSE(pp.segmentFree({2.30, 0.9}, {2.30, -0.9}));
  EXPECT_GT(pp.plan({2.30, 0.9}, {2.30, -0.9}).size(), 2u);
  EXPECT_FALSE(pp.segmentFree({0.5, 1.55}, {1.7, 1.55}));
  EXPECT_GT(pp.plan({0.5, 1.55}, {1.7, 1.55}).size(), 2u);
}

TEST(PathPlanner, StraightWhenClear) {
  const cp::World w = defaultWorld();
  const cp::PathPlanner pp(w);
  const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> cases = {
      {{-1.0, -0.5}, {0.5, 0.5}}, {{0.0, 0.0}, {1.5, 0.0}}, {{-0.5, -0.4}, {-1.2, 1.0}}, {{1.2, 1.0}, {1.2, -1.0}}};
  for (const auto& [a, b] : cases) {
    ASSERT_TRUE(pp.segmentFree(a, b));
    const auto path = pp.plan(a, b);
    ASSERT_EQ(path.size(), 2u) << "(" << a.transpose() << ") -> (" << b.transpose() << ")";
    EXPECT_NEAR(pp.pathLength(path), (b - a).norm(), 1e-9);
  }
  // A start inside an inflated obstacle may leave it; targets inside get nearestFree.
  const Eigen::Vector2d beacon(1.1, 1.65);
  EXPECT_FALSE(pp.free(beacon));
  const Eigen::Vector2d nf = pp.nearestFree(beacon);
  EXPECT_TRUE(pp.free(nf));
  EXPECT_LT((nf - beacon).norm(), 0.5);
  EXPECT_FALSE(pp.plan(Eigen::Vector2d(0.0, 0.0), nf).empty());
  // Outside the carpet there is nowhere to go.
  EXPECT_FALSE(pp.free(Eigen::Vector2d(3.5, 0.0)));
}

}  // namespace
