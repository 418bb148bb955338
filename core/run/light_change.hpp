// How a run met the changes of light it went through (issue 10, item 4): each true
// change (LearnRunResult::lightChanges) against the planner's relearn episodes.
#pragma once

#include <vector>

#include "chromaplan/run/learning_run.hpp"

namespace cp {

struct LightChangeOutcome {
  double changeAt = 0;  // robot seconds (truth)
  // The first episode detected at or after the change and before the next one; -1: none.
  int episode = -1;
  double detectionDelay = -1;  // detectedAt - changeAt; -1 if not detected
  double relearnTime = -1;     // relearntAt - detectedAt; -1 if not relearnt within the run
  bool relearnt = false;       // that episode relearnt its colors with none failed
};

std::vector<LightChangeOutcome> matchLightChanges(const std::vector<double>& changes,
                                                  const std::vector<RelearnEpisode>& relearns);
// Episodes that answer no change: detected before the first change, or not the first
// episode after one.
int falseAlarms(const std::vector<double>& changes, const std::vector<RelearnEpisode>& relearns);

}  // namespace cp
