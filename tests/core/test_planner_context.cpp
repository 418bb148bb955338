// The context check (docs/planner.md): a candidate region whose surroundings do not show
// the colors already learnt where the world model puts them is not learnt. The case is
// dev world 7 of generator seed 83311 with the run seed its eval trial drew: after a
// re-localization the estimate is 0.6 m off with a tight spread, the target search finds
// a patch of the room beside beacon_0 of the beacon band's size, and without the check
// the room's grey is learnt and certified as yellow.
#include <gtest/gtest.h>

#include <cstdio>

#include "chromaplan/run/learning_run.hpp"
#include "chromaplan/world/world_generator.hpp"
#include "region_views_support.hpp"

namespace {

struct YellowOutcome {
  bool learnt = false;
  cp::test::Counts views;
};

YellowOutcome learnYellow(double contextShare) {
  const cp::World w = cp::generateWorld(83311, 7).world;
  cp::LearnRunOptions opt;
  opt.sim.seed = 1489710132081259851ULL;
  opt.planner.contextShare = contextShare;
  const cp::LearnRunResult r = cp::runLearning(w, opt);
  YellowOutcome out;
  for (const auto& c : r.colors) out.learnt |= c.name == "yellow" && c.learnt;
  out.views = cp::test::offCentreViews(w, r.map, "yellow", 0.15, 0.1);
  std::printf("  contextShare %.2f: yellow learnt %d, labels %lld of %lld core pixels of its regions\n", contextShare,
              out.learnt, static_cast<long long>(out.views.coreHit), static_cast<long long>(out.views.core));
  return out;
}

TEST(PlannerContext, WithoutTheCheckThisRunCertifiesTheRoomAsYellow) {
  // The failure the check exists for, reproduced: if this stops failing without the check,
  // the next test no longer tests anything.
  const YellowOutcome off = learnYellow(0.0);
  ASSERT_GT(off.views.core, 2000);
  EXPECT_TRUE(off.learnt);
  EXPECT_LT(off.views.coreHit, 0.1 * off.views.core);
}

TEST(PlannerContext, ARoomPatchBesideABeaconIsNotLearntAsItsBand) {
  const YellowOutcome on = learnYellow(cp::PlannerOptions{}.contextShare);
  ASSERT_GT(on.views.core, 2000);
  // Yellow is learnt from the right surface or not at all; a certified yellow must label it.
  if (on.learnt) {
    EXPECT_GE(on.views.coreHit, 0.8 * on.views.core);
  }
  EXPECT_TRUE(on.learnt) << "the planner re-localized and then found yellow on these seeds";
}

}  // namespace
