// The events of a run as timeline ticks (issue 11 item 3): phase changes, colors
// learnt, relearnt or failed, localization lost and found again, and relearning after
// a change of light, computed from what every frame recorded. No GUI: the Run control
// panel only draws what timelineEvents() returns, at the x timelineTickX() gives.
#pragma once

#include <string>
#include <vector>

#include "chromaplan/plan/planner.hpp"
#include "chromaplan/views/run_timeline.hpp"

namespace cp::views {

// What one frame says about the planner (RecordedFrame has more).
struct TimelineFrame {
  double time = 0;
  PlannerPhase phase = PlannerPhase::SelectColor;
  std::string event;                        // the planner's last event text
  bool relearning = false;                  // PlannerState::relearning
  std::vector<ColorProgressView> progress;  // per schedule color
};

// One event per change between consecutive frames, in frame order. A turn's end (the
// color that was active is no longer) is ColorLearnt or ColorFailed by that color's
// progress; Validate -> Search is a failed Valid(); entering and leaving Relocalize are
// Lost and Relocalized; the relearning flag's edges are Relearn and RelearnEnd (a
// turn abandoned for relearning gives no outcome). Every other phase change is a Phase
// event. Frame 0 gives none.
std::vector<TimelineEvent> timelineEvents(const std::vector<TimelineFrame>& frames);

const char* toString(TimelineEventKind k);

// The x of `frame`'s value on an ImGui integer slider spanning [x0, x0 + width) over
// frames 0..frameCount-1 (the grab's centre, as ImGui's SliderBehavior places it:
// 2 px padding, grab max(usable / frames, grabMinSize) wide).
float timelineTickX(int frame, int frameCount, float x0, float width, float grabMinSize);

// Indices into `events` whose ticks lie within `radius` px of `x` (nearest first).
std::vector<int> eventsNear(const std::vector<TimelineEvent>& events, float x, float radius, int frameCount, float x0,
                            float width, float grabMinSize);

}  // namespace cp::views
