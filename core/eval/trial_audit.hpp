// What a reviewer checks in every trial besides the figures:
//  - honesty: did the robot's true pose leave the carpet, did its body overlap
//    anything solid (landmarks, goals, walls)? The world is solid now, so both
//    should be 0; the eval counts them instead of assuming it;
//  - why a trial failed, in categories that explain it without reading logs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "chromaplan/eval/map_score.hpp"
#include "chromaplan/run/learning_run.hpp"
#include "chromaplan/world/collision.hpp"

namespace cp {

struct HonestyCount {
  int64_t poses = 0;         // true poses checked
  int64_t offCarpet = 0;     // of them, centre outside the carpet (|x| > L/2 + border or |y| > W/2 + border)
  int64_t bodyOverlaps = 0;  // of them, body footprint overlapping something solid
  void add(const HonestyCount& o) { poses += o.poses, offCarpet += o.offCarpet, bodyOverlaps += o.bodyOverlaps; }
};

class HonestyChecker {
 public:
  HonestyChecker(const World& world, const BodyShape& body);
  void check(const Pose2& truth);  // one true pose (every frame of a run or drive)
  const HonestyCount& count() const { return count_; }

 private:
  BodyCollider collider_;
  double hx_, hy_;
  HonestyCount count_;
};

// Failure categories, one entry per cause (a trial may have several).
namespace failure {
inline constexpr const char* kBlocked = "blocked";  // contacts with the solid world during a failed color's turn
inline constexpr const char* kLost = "lost";        // true pose error > kLostMetres when the search failed
inline constexpr const char* kRegionNotFound = "region not found";  // no view, rotation threshold, no path
inline constexpr const char* kTimeLimit = "time limit";             // Time[Color] or the run's robot-time budget
inline constexpr const char* kInvalidModel = "invalid model";       // Valid() failed
inline constexpr const char* kNotVerified =
    "not verified";                                     // self-certified, but a color failed the ground-truth check
inline constexpr const char* kUnchecked = "unchecked";  // self-certified, a color had < 500 scored pixels
inline constexpr const char* kOther = "other";          // a failure text none of the above matches
inline constexpr double kLostMetres = 0.30;
}  // namespace failure

struct TrialFailure {
  std::string category, color, detail;
};

// The failure categories of one run. `score` is the learnt map's score on the
// test drive (null or unscored: no ground-truth check).
std::vector<TrialFailure> classifyFailures(const LearnRunResult& run, const MapScore* score);

}  // namespace cp
