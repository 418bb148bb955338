#include "chromaplan/eval/trial_audit.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace cp {

HonestyChecker::HonestyChecker(const World& world, const BodyShape& body)
    : collider_(world, body),
      hx_(world.field.length / 2 + world.field.border),
      hy_(world.field.width / 2 + world.field.border) {}

void HonestyChecker::check(const Pose2& truth) {
  ++count_.poses;
  count_.offCarpet += std::abs(truth.x) > hx_ || std::abs(truth.y) > hy_;
  count_.bodyOverlaps += collider_.collides(truth);
}

namespace {

std::string percent(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100 * v << "%";
  return s.str();
}

bool contains(const std::string& s, const char* what) {
  return s.find(what) != std::string::npos;
}

// The planner's failure text -> category. Texts come from core/plan and core/run.
const char* categoryOf(const std::string& why) {
  if (contains(why, "time limit") || contains(why, "robot-time budget")) return failure::kTimeLimit;
  if (contains(why, "Valid()")) return failure::kInvalidModel;
  if (contains(why, "rotation threshold") || contains(why, "region") || contains(why, "view") ||
      contains(why, "pose sees") || contains(why, "path"))
    return failure::kRegionNotFound;
  return failure::kOther;
}

// The trajectory point at or just before t (the first if t precedes it).
const TrajectoryPoint* pointAt(const std::vector<TrajectoryPoint>& traj, double t) {
  const TrajectoryPoint* best = traj.empty() ? nullptr : &traj.front();
  for (const auto& p : traj)
    if (p.t <= t) best = &p;
  return best;
}

}  // namespace

std::vector<TrialFailure> classifyFailures(const LearnRunResult& run, const MapScore* score) {
  std::vector<TrialFailure> out;
  for (const auto& c : run.colors) {
    if (c.learnt) continue;
    // When the search failed: the last "gave up on <color>" event; a turn the run
    // cut short ends with the run.
    double tFail = -1;
    const std::string gaveUp = "gave up on " + c.name;
    for (const auto& e : run.plan)
      if (e.event == gaveUp || e.event.rfind(gaveUp + ":", 0) == 0) tFail = e.t;
    Pose2 truth = run.finalTruth, est = run.finalEstimate;
    if (tFail >= 0)
      if (const TrajectoryPoint* p = pointAt(run.trajectory, tFail)) truth = p->truth, est = p->estimate;
    const double err = std::hypot(truth.x - est.x, truth.y - est.y);
    std::ostringstream detail;
    detail << std::fixed << std::setprecision(2) << c.failure << " (pose error " << err << " m)";
    out.push_back({err > failure::kLostMetres ? failure::kLost : categoryOf(c.failure), c.name, detail.str()});
    int contacts = 0;
    for (const auto& e : run.plan) {
      if (e.event != "blocked") continue;
      const TrajectoryPoint* p = pointAt(run.trajectory, e.t);
      contacts += p && p->color == c.name;
    }
    if (contacts > 0)
      out.push_back({failure::kBlocked, c.name, std::to_string(contacts) + " contact(s) during its turns"});
  }
  if (!run.success || !score || !score->scored()) return out;
  for (const auto& k : checkColors(*score)) {
    if (k.verdict == ColorCheck::Verdict::Pass) continue;
    const bool fail = k.verdict == ColorCheck::Verdict::Fail;
    out.push_back({fail ? failure::kNotVerified : failure::kUnchecked, k.color,
                   "recall " + percent(k.recall) + ", precision " + percent(k.precision) + " over " +
                       std::to_string(k.pixels) + " px" + (fail ? "" : " (fewer than 500: cannot be checked)")});
  }
  return out;
}

}  // namespace cp
