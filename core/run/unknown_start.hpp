// Unknown start (issue 13): where a trial's robot is put, and how the run reports its
// bootstrap — time to the first confident fix, the mode chosen, the hypotheses and the
// mode switches (with the colors relabelled or relearnt).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "chromaplan/run/learning_run.hpp"

namespace cp {

// A pose drawn uniformly over the legal poses: on the carpet, with the body's clearance
// from everything solid, any heading. Deterministic for the seed.
Pose2 randomLegalStart(const World& world, uint64_t seed);

// How the run's first fix compares with the truth (the simulator's pose at that time).
struct FixOutcome {
  bool fixed = false;           // a confident fix was taken
  double fixTime = -1;          // robot seconds
  double errorXY = -1;          // metres, at the fix
  double errorTheta = -1;       // radians, at the fix
  bool wrongMode = false;       // the fix was more than 0.5 m or 45 degrees off
  bool finalWrongMode = false;  // the run ended more than 0.5 m or 45 degrees off
  bool ambiguous = false;       // some other hypothesis was never contradicted
  int switches = 0;
};
FixOutcome fixOutcome(const LearnRunResult& r);

// summary.json's "unknown_start" object.
nlohmann::json unknownStartJson(const LearnRunResult& r);
// report.md's "Unknown start" section.
std::string unknownStartSection(const LearnRunResult& r);

}  // namespace cp
