#include "chromaplan/views/run/timeline_events.hpp"

#include <algorithm>
#include <cmath>

namespace cp::views {

namespace {

constexpr Rgb kPhaseRgb{150, 150, 160};
constexpr Rgb kLostRgb{235, 60, 60};
constexpr Rgb kFoundRgb{120, 220, 120};
constexpr Rgb kRelearnRgb{255, 215, 60};

int activeColor(const TimelineFrame& f) {
  for (size_t i = 0; i < f.progress.size(); ++i)
    if (f.progress[i].active) return static_cast<int>(i);
  return -1;
}

// "what: event", or the event alone where it already says what ("learnt pink: ...").
std::string withEvent(std::string what, const std::string& event) {
  if (event.empty()) return what;
  return event.rfind(what, 0) == 0 ? event : what + ": " + event;
}

}  // namespace

const char* toString(TimelineEventKind k) {
  switch (k) {
    case TimelineEventKind::Phase:
      return "phase";
    case TimelineEventKind::ColorLearnt:
      return "color learnt";
    case TimelineEventKind::ColorFailed:
      return "color failed";
    case TimelineEventKind::Lost:
      return "lost";
    case TimelineEventKind::Relocalized:
      return "relocalized";
    case TimelineEventKind::Relearn:
      return "relearn";
    case TimelineEventKind::RelearnEnd:
      return "relearn end";
  }
  return "?";
}

std::vector<TimelineEvent> timelineEvents(const std::vector<TimelineFrame>& frames) {
  std::vector<TimelineEvent> out;
  bool relearnt = false;  // a relearning episode has begun: learnt colors are relearnt
  for (size_t i = 1; i < frames.size(); ++i) {
    const TimelineFrame& prev = frames[i - 1];
    const TimelineFrame& f = frames[i];
    auto add = [&](TimelineEventKind k, Rgb rgb, std::string label, std::string color = {}) {
      TimelineEvent e;
      e.frame = static_cast<int>(i);
      e.time = f.time;
      e.kind = k;
      e.rgb = rgb;
      e.label = std::move(label);
      e.color = std::move(color);
      out.push_back(std::move(e));
    };
    // The relearning flag first: its start also abandons a turn (no color outcome then).
    if (f.relearning && !prev.relearning) {
      relearnt = true;
      add(TimelineEventKind::Relearn, kRelearnRgb, withEvent("relearning", f.event));
      continue;
    }
    if (!f.relearning && prev.relearning) add(TimelineEventKind::RelearnEnd, kRelearnRgb, "relearning ended");
    const int a = activeColor(prev);
    const bool turnEnded = a >= 0 && a < static_cast<int>(f.progress.size()) && activeColor(f) != a;
    if (f.phase == prev.phase && !turnEnded) continue;
    const ColorProgressView* c = a >= 0 && a < static_cast<int>(f.progress.size()) ? &f.progress[a] : nullptr;
    if (f.phase == PlannerPhase::Relocalize) {
      add(TimelineEventKind::Lost, kLostRgb, withEvent("lost", f.event));
    } else if (prev.phase == PlannerPhase::Relocalize) {
      add(TimelineEventKind::Relocalized, kFoundRgb, withEvent("re-localization ended", f.event));
    } else if (turnEnded && c->gaveUp) {
      add(TimelineEventKind::ColorFailed, c->rgb, withEvent("failed " + c->name, f.event), c->name);
    } else if (turnEnded && c->learnt) {
      add(TimelineEventKind::ColorLearnt, c->rgb, withEvent((relearnt ? "relearnt " : "learnt ") + c->name, f.event),
          c->name);
    } else if (c && prev.phase == PlannerPhase::Validate && f.phase == PlannerPhase::Search) {
      add(TimelineEventKind::ColorFailed, c->rgb, withEvent(c->name + " failed Valid()", f.event), c->name);
    } else {
      add(TimelineEventKind::Phase, kPhaseRgb, withEvent(std::string("phase ") + toString(f.phase), f.event));
    }
  }
  return out;
}

float timelineTickX(int frame, int frameCount, float x0, float width, float grabMinSize) {
  constexpr float kGrabPadding = 2.0f;
  const float sliderSz = std::max(0.0f, width - 2 * kGrabPadding);
  const int range = std::max(frameCount - 1, 0);
  const float grab = std::min(std::max(sliderSz / (range + 1), grabMinSize), sliderSz);
  const float lo = x0 + kGrabPadding + grab / 2, hi = x0 + width - kGrabPadding - grab / 2;
  const float t = range > 0 ? static_cast<float>(std::clamp(frame, 0, range)) / range : 0.0f;
  return lo + (hi - lo) * t;
}

std::vector<int> eventsNear(const std::vector<TimelineEvent>& events, float x, float radius, int frameCount, float x0,
                            float width, float grabMinSize) {
  std::vector<std::pair<float, int>> hits;
  for (size_t i = 0; i < events.size(); ++i) {
    const float d = std::fabs(timelineTickX(events[i].frame, frameCount, x0, width, grabMinSize) - x);
    if (d <= radius) hits.emplace_back(d, static_cast<int>(i));
  }
  std::stable_sort(hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<int> out;
  for (const auto& h : hits) out.push_back(h.second);
  return out;
}

}  // namespace cp::views
