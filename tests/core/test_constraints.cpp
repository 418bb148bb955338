// The paper's heuristic constraints: 600 mm between landmarks and the 90-degree
// rule for same-dimension single-color objects.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "chromaplan/sim/sim_worlds.hpp"
#include "chromaplan/util/math.hpp"
#include "chromaplan/world/constraints.hpp"
#include "chromaplan/world/world_io.hpp"

namespace {
cp::World defaultWorld() {
  return cp::loadWorld(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds/default.json");
}
int indexOf(const cp::World& w, const std::string& id) {
  for (size_t i = 0; i < w.objects.size(); ++i)
    if (w.objects[i].id == id) return static_cast<int>(i);
  return -1;
}
}  // namespace

TEST(Constraints, BundledWorldsSatisfyThem) {
  namespace fs = std::filesystem;
  for (auto& e : fs::recursive_directory_iterator(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds")) {
    if (e.path().extension() != ".json") continue;
    auto v = cp::checkConstraints(cp::loadWorld(e.path().string()));
    EXPECT_TRUE(v.empty()) << e.path() << ": " << (v.empty() ? "" : v[0].message);
  }
}

TEST(Constraints, DetectsObjectsCloserThan600mm) {
  cp::World w = defaultWorld();
  int b = indexOf(w, "beacon_pink_yellow");
  int g = indexOf(w, "goal_yellow");
  ASSERT_GE(b, 0);
  // Put the beacon 0.55 m from the goal's side panel end (x 2.2..2.5, y 0.4):
  // beacon radius 0.05, so the centre is 0.60 m from the panel end point.
  w.objects[b].pose.x = 2.2;
  w.objects[b].pose.y = 0.4 + 0.60;
  auto v = cp::checkConstraints(w);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].rule, cp::ConstraintViolation::Rule::MinDistance);
  EXPECT_NEAR(v[0].value, 0.55, 1e-6);
  EXPECT_TRUE((v[0].objectA == b && v[0].objectB == g) || (v[0].objectA == g && v[0].objectB == b));
  EXPECT_NE(v[0].message.find("beacon_pink_yellow"), std::string::npos);
  // Just outside the limit passes.
  w.objects[b].pose.y = 0.4 + 0.66;
  EXPECT_TRUE(cp::checkConstraints(w).empty());
}

TEST(Constraints, NinetyDegreeRuleForSameDimensionSingleColorObjects) {
  cp::World w = defaultWorld();
  int blue = indexOf(w, "goal_blue");
  // Move the blue goal to the north side line near the yellow end: from the
  // yellow goal's viewing pose the two goals are well within 90 degrees.
  w.objects[blue].pose = cp::Pose2{1.2, 1.6, -M_PI / 2};
  auto v = cp::checkConstraints(w);
  bool found = false;
  for (const auto& x : v)
    if (x.rule == cp::ConstraintViolation::Rule::SameDimensionAngle) {
      found = true;
      EXPECT_LT(x.value, M_PI / 2);
    }
  EXPECT_TRUE(found);
  // Different dimensions: the rule does not apply.
  for (auto& r : w.objects[blue].regions) r.width *= 0.5;
  for (const auto& x : cp::checkConstraints(w)) EXPECT_NE(x.rule, cp::ConstraintViolation::Rule::SameDimensionAngle);
}

TEST(Constraints, TwoColorObjectsAreExemptFromTheAngleRule) {
  cp::World w = defaultWorld();
  // Beacons are two-band objects of identical size a few metres apart: never a violation.
  for (const auto& x : cp::checkConstraints(w)) EXPECT_NE(x.rule, cp::ConstraintViolation::Rule::SameDimensionAngle);
}

TEST(Constraints, CanonicalViewPoseFacesTheObject) {
  cp::World w = defaultWorld();
  int g = indexOf(w, "goal_yellow");
  cp::Pose2 p = cp::canonicalViewPose(w, g);
  EXPECT_LT(p.x, 2.2);
  EXPECT_NEAR(p.y, 0.0, 1e-6);
  EXPECT_NEAR(p.theta, 0.0, 1e-6);
}

namespace {

// Field by field, bit for bit: the grid must give exactly what every-pair gives.
void expectSameViolations(const std::vector<cp::ConstraintViolation>& fast,
                          const std::vector<cp::ConstraintViolation>& oracle, const std::string& what) {
  ASSERT_EQ(fast.size(), oracle.size()) << what;
  for (size_t i = 0; i < fast.size(); ++i) {
    EXPECT_EQ(fast[i].rule, oracle[i].rule) << what << " #" << i;
    EXPECT_EQ(fast[i].objectA, oracle[i].objectA) << what << " #" << i;
    EXPECT_EQ(fast[i].objectB, oracle[i].objectB) << what << " #" << i;
    EXPECT_EQ(std::memcmp(&fast[i].value, &oracle[i].value, sizeof(double)), 0) << what << " #" << i;
    EXPECT_EQ(fast[i].limit, oracle[i].limit) << what << " #" << i;
    EXPECT_EQ(fast[i].message, oracle[i].message) << what << " #" << i;
  }
}

}  // namespace

// Probe finding 6: the check was quadratic. The grid and the dimension sort must find exactly
// the violations, in the same order, that testing every pair finds.
TEST(Constraints, GridGivesExactlyThePairwiseResult) {
  size_t rule1 = 0, rule2 = 0, placement = 0;
  for (uint64_t seed = 1; seed <= 2; ++seed)
    for (int n : {30, 200})
      for (double spacing : {0.6, 2.0})
        for (bool mixed : {false, true}) {
          const cp::World w = cp::sim::makeCrowdedWorld(n, seed, spacing, mixed);
          for (double minDistance : {0.6, 0.0, 2.5}) {
            cp::ConstraintOptions opt;
            opt.minDistance = minDistance;
            const auto fast = cp::checkConstraints(w, opt);
            expectSameViolations(fast, cp::checkConstraintsPairwise(w, opt),
                                 w.name + " seed " + std::to_string(seed) + " spacing " + std::to_string(spacing) +
                                     " mixed " + std::to_string(mixed) + " min " + std::to_string(minDistance));
            for (const auto& v : fast) {
              rule1 += v.rule == cp::ConstraintViolation::Rule::MinDistance;
              rule2 += v.rule == cp::ConstraintViolation::Rule::SameDimensionAngle;
              placement += v.rule == cp::ConstraintViolation::Rule::Placement;
            }
          }
        }
  // The worlds exercise every rule, so the comparison is not vacuous.
  EXPECT_GT(rule1, 500u) << rule1;
  EXPECT_GT(rule2, 500u) << rule2;
  EXPECT_GT(placement, 0u);
}

TEST(Constraints, GridGivesThePairwiseResultOnTheBundledAndEditedWorlds) {
  namespace fs = std::filesystem;
  for (auto& e : fs::recursive_directory_iterator(std::string(CHROMAPLAN_SOURCE_DIR) + "/worlds")) {
    if (e.path().extension() != ".json") continue;
    cp::World w = cp::loadWorld(e.path().string());
    expectSameViolations(cp::checkConstraints(w), cp::checkConstraintsPairwise(w), e.path().string());
    // Crowd the landmarks towards the centre so that pairs violate both rules.
    for (auto& o : w.objects) o.pose.x *= 0.3, o.pose.y *= 0.3;
    expectSameViolations(cp::checkConstraints(w), cp::checkConstraintsPairwise(w), e.path().string() + " crowded");
  }
}

// A start whose body overlaps a wall is refused, though its centre is 12 cm from the wall
// (walls are not landmarks, and the landmark rule looks at the centre only); 25 cm is legal.
TEST(Constraints, StartBodyMustNotOverlapAnythingSolid) {
  cp::World w = defaultWorld();
  w.start = {0.0, -1.8 + 0.12, -cp::kPi / 2};  // facing wall_south: the body reaches 16 cm ahead
  auto v = cp::checkConstraints(w);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].rule, cp::ConstraintViolation::Rule::Placement);
  EXPECT_NE(v[0].message.find("overlaps object 'wall_south'"), std::string::npos) << v[0].message;
  w.start.y = -1.8 + 0.25;
  EXPECT_TRUE(cp::checkConstraints(w).empty());
  w.start = {0.0, -1.8 + 0.12, 0.0};  // side-on: 9 cm half-width, clear of the wall
  EXPECT_TRUE(cp::checkConstraints(w).empty());
}
