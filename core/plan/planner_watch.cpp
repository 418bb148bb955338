// Beyond the paper: what the planner does with known regions once colors are
// learnt - geometry-gated refinement of the learnt Gaussians, the change-of-light
// monitor, relearning every color under the new light without giving up the map
// in use, and the Watch phase that visits the regions with the least evidence.
#include <algorithm>
#include <cmath>
#include <limits>

#include "chromaplan/color/learn.hpp"
#include "chromaplan/plan/planner.hpp"
#include "chromaplan/util/math.hpp"

namespace cp {

bool Planner::localizedWell(double slack) const {
  // Refinement needs a confident estimate. The light monitor (slack > 1) also
  // listens when the filter has just called itself lost or suspect: a change of
  // light is exactly what makes the landmarks disagree, while the spread still
  // says where the robot stands.
  const ParticleFilter& pf = loc_.filter();
  if (slack <= 1 && (pf.lost() || pf.suspect())) return false;
  const Eigen::Matrix3d c = pf.covariance();
  return std::sqrt(std::max(0.0, c(0, 0) + c(1, 1))) <= slack * opt_.localizedSd &&
         std::sqrt(std::max(0.0, c(2, 2))) <= slack * opt_.localizedHeadingSd;
}

PoseUncertainty Planner::poseUncertainty(const Pose2& est) const {
  const Eigen::Matrix3d c = loc_.filter().covariance();
  return {est, std::sqrt(std::max(0.0, c(0, 0))), std::sqrt(std::max(0.0, c(1, 1))), std::sqrt(std::max(0.0, c(2, 2)))};
}

void Planner::observeBackground(const Tick& t) {
  if (!opt_.backgroundModel || !t.haveImage || t.now - lastBackground_ < opt_.backgroundInterval) return;
  // The erosion follows the spread, so a looser estimate than refinement's still gives clean
  // samples (fewer of them).
  if (!localizedWell(opt_.backgroundSlack)) return;
  lastBackground_ = t.now;
  cv::Mat m = backgroundSamples(world_, opt_.robot.camera, opt_.robot.head, t.frame.head, poseUncertainty(t.est),
                                opt_.knownRegions);
  if (m.empty()) return;
  // A pixel that the single-view Gaussians (the strict map, no intensity ray) give a learnt
  // color is no evidence against that color: it is most likely the color itself. When many
  // of them are the floor's color, the filter is confident but wrong (the room projected onto
  // the carpet), and the whole frame is left out. Only the floor counts for that: where
  // white's own Gaussian already reaches the room's grey, those pixels say nothing of the pose.
  const int floor = firstColorOf(world_, ObjectKind::Carpet);
  int64_t n = 0, onFloor = 0;
  for (int y = 0; y < m.rows; ++y) {
    uint8_t* mk = m.ptr<uint8_t>(y);
    const uint8_t* p = t.frame.image.ptr<uint8_t>(y);
    for (int x = 0; x < m.cols; ++x) {
      if (!mk[x]) continue;
      ++n;
      const color::Label l = blockMap_.lookup(p[3 * x], p[3 * x + 1], p[3 * x + 2]);
      if (l == 0) continue;
      mk[x] = 0;
      onFloor += l == labelOf(floor);
    }
  }
  if (static_cast<double>(onFloor) > opt_.backgroundClaimedShare * static_cast<double>(n)) return;
  background_.add(t.frame.image, m, opt_.background.stride);
}

void Planner::clearBackground(const color::ColorModelSet& set, color::ColorMap& map) const {
  if (opt_.backgroundModel) color::clearBackgroundCells(set, background_, opt_.background, map);
}

std::vector<bool> Planner::learningKnown() const {
  if (state_.relearning) return relearnt_;
  return knownColors();
}

void Planner::observeKnownRegions(const Tick& t) {
  // While relearning, the models in use are the ones the light made wrong: they
  // neither refine nor raise another alarm until the episode ends.
  const bool detect = opt_.detectLightChange && opt_.watchTime > 0;
  if (!t.haveImage || state_.relearning || (!opt_.refine && !detect)) return;
  const bool confident = localizedWell(1.0);
  if (!confident && !(detect && localizedWell(2.0))) return;
  std::vector<bool> known(world_.colors.size(), false);
  for (const auto& p : progress_) known[p.colorIndex] = p.learnt && p.valid && models_.inMap(labelOf(p.colorIndex));
  if (std::none_of(known.begin(), known.end(), [](bool k) { return k; })) return;
  const std::vector<KnownRegionSample> samples = knownRegionSamples(
      world_, opt_.robot.camera, opt_.robot.head, t.frame.head, poseUncertainty(t.est), known, opt_.knownRegions);
  if (samples.empty()) return;
  if (confident)
    for (const auto& s : samples) ++regionEvidence_[s.regionIndex];

  if (detect) {
    std::vector<ColorEvidence> ev(world_.colors.size());
    const double b2 = opt_.lightMonitor.outsideBound * opt_.lightMonitor.outsideBound;
    for (const auto& s : samples) {
      ColorEvidence& e = ev[s.colorIndex];
      e.color = world_.colors[s.colorIndex].name;
      const color::Label label = labelOf(s.colorIndex);
      e.modelY = models_.at(label).stats.mean(0);
      const color::Mahalanobis2 d2(models_, label);  // the color's constants once, not per pixel
      for (int y = 0; y < s.mask.rows; ++y) {
        const uint8_t* m = s.mask.ptr<uint8_t>(y);
        const uint8_t* p = t.frame.image.ptr<uint8_t>(y);
        for (int x = 0; x < s.mask.cols; ++x) {
          if (!m[x]) continue;
          ++e.pixels;
          e.sumY += p[3 * x];
          e.outside += d2(p[3 * x], p[3 * x + 1], p[3 * x + 2]) > b2;
          const color::Label l = blockMap_.lookup(p[3 * x], p[3 * x + 1], p[3 * x + 2]);
          e.otherColor += l != 0 && l != label;
        }
      }
    }
    if (monitor_.observe(t.now, ev)) {
      startRelearn(t.now, monitor_.trigger());
      return;
    }
  }
  if (opt_.refine && confident) refine(t, samples);
}

void Planner::refine(const Tick& t, const std::vector<KnownRegionSample>& samples) {
  const size_t n = world_.colors.size();
  std::vector<cv::Mat> byColor(n);  // this frame's sampled pixels per color
  for (const auto& s : samples) {
    if (byColor[s.colorIndex].empty())
      byColor[s.colorIndex] = s.mask.clone();
    else
      byColor[s.colorIndex] |= s.mask;
    pending_[s.colorIndex].merge(
        color::gatePixels(models_, labelOf(s.colorIndex), t.frame.image, s.mask, opt_.refineUpdate.gate));
  }
  // One color per frame at most, each at most every refineInterval: map rebuilds
  // stay at a bounded rate. The color with the most new evidence goes first.
  int best = -1;
  for (size_t k = 0; k < n; ++k) {
    if (byColor[k].empty() || pending_[k].count() < static_cast<uint64_t>(opt_.refineUpdate.minPixels)) continue;
    if (t.now - lastRefine_[k] < opt_.refineInterval) continue;
    if (best < 0 || pending_[k].count() > pending_[best].count()) best = static_cast<int>(k);
  }
  if (best < 0) return;
  const color::Label label = labelOf(best);
  RefineUpdate u;
  u.t = t.now;
  u.color = world_.colors[best].name;
  u.pixels = static_cast<int64_t>(pending_[best].count());
  color::ColorModelSet tentative = models_;
  tentative.at(label).stats = color::updatedStats(models_.at(label).stats, pending_[best], opt_.refineUpdate);
  color::ColorMap tentativeMap;
  color::buildColorMap(tentative, tentativeMap);
  clearBackground(tentative, tentativeMap);
  // Validation: the color's own regions in this frame must still come out in it,
  // and no other known color in view may lose its regions to the update.
  // A region that already fails (a thin line of mixed pixels) may still take an
  // update that clearly improves it.
  const double ownBefore = color::labelledFraction(map_, t.frame.image, byColor[best], label);
  const double own = color::labelledFraction(tentativeMap, t.frame.image, byColor[best], label);
  u.accepted = own >= opt_.validFraction || own > ownBefore + 0.05;
  if (!u.accepted)
    u.why = "its own regions would be " + std::to_string(static_cast<int>(100 * own)) + "% labelled (now " +
            std::to_string(static_cast<int>(100 * ownBefore)) + "%)";
  for (size_t k = 0; k < n && u.accepted; ++k) {
    if (static_cast<int>(k) == best || byColor[k].empty()) continue;
    const color::Label lk = labelOf(static_cast<int>(k));
    const double before = color::labelledFraction(map_, t.frame.image, byColor[k], lk);
    const double after = color::labelledFraction(tentativeMap, t.frame.image, byColor[k], lk);
    if (after < before - 0.02) {
      u.accepted = false;
      u.why = world_.colors[k].name + " would lose " + std::to_string(static_cast<int>(100 * (before - after))) +
              " points of its regions";
    }
  }
  if (u.accepted) {
    models_ = tentative;
    const color::GaussStats& s = models_.at(label).stats;
    for (int ch = 0; ch < 3; ++ch) {
      u.mean[ch] = s.mean(ch);
      u.var[ch] = s.variance(ch);
    }
    rebuildMap(t.now);
    ++state_.refineUpdates;
  } else {
    ++state_.refineRefused;
  }
  pending_[best].reset();
  lastRefine_[best] = t.now;
  refineLog_.push_back(u);
}

void Planner::startRelearn(double now, const std::string& trigger) {
  RelearnEpisode e;
  e.detectedAt = now;
  e.trigger = trigger;
  relearns_.push_back(e);
  // The room looks different under the new light too: its old samples would claim the
  // cells a dimmed color moves into.
  background_.clear();
  lastBackground_ = -1e9;
  // A turn in progress is abandoned: its pixels were seen under two lights.
  if (state_.colorIndex >= 0) {
    ColorProgress& p = current();
    if (!p.learnt) models_.at(labelOf(state_.colorIndex)).stats.reset();
    state_.colorIndex = -1;
    state_.targetRegion = -1;
  }
  state_.relearning = true;
  oldMap_ = map_;
  oldBlockMap_ = blockMap_;
  work_ = models_;
  for (size_t k = 1; k <= work_.size(); ++k) {
    color::ColorModel& m = work_.at(static_cast<color::Label>(k));
    m.stats.reset();
    m.enabled = true;
    m.valid = false;
  }
  relearnt_.assign(world_.colors.size(), false);
  state_.queue.clear();
  for (const auto& p : progress_) state_.queue.push_back(p.colorIndex);
  requeued_.clear();
  for (auto& s : pending_) s.reset();
  monitor_.reset();
  state_.path.clear();
  rebuildMap(now);
  enter(PlannerPhase::SelectColor, "change of light detected: " + trigger +
                                       "; relearning every color (the old map "
                                       "stays in use until each new color validates)");
}

void Planner::colorRelearnt(int colorIndex, double now) {
  relearnt_[colorIndex] = true;
  const color::Label label = labelOf(colorIndex);
  models_.at(label) = work_.at(label);
  relearns_.back().relearnt.push_back(world_.colors[colorIndex].name);
  rebuildMap(now);
}

void Planner::endOfQueue(double now) {
  if (state_.relearning) {
    RelearnEpisode& e = relearns_.back();
    bool all = true;
    for (auto& p : progress_) {
      if (relearnt_[p.colorIndex]) continue;
      all = false;
      e.failed.push_back(p.name);
      // The old model stays in the map, but it was not confirmed under the new light.
      p.valid = false;
      p.failure = "not relearnt after the change of light at " + std::to_string(e.detectedAt).substr(0, 5) +
                  " s: " + (p.failure.empty() ? "no turn succeeded" : p.failure);
    }
    if (all) e.relearntAt = now;
    state_.relearning = false;
    monitor_.reset();
    rebuildMap(now);  // the models in use, all of them, under the usual rules again
  }
  // Every valid color matched its region under the light it was learnt or relearnt in; the
  // monitor judges them from here on, until their calm window passes without a calm frame.
  for (const auto& p : progress_)
    if (p.learnt && p.valid) monitor_.arm(p.name);
  if (state_.watchUntil < 0) state_.watchUntil = now + opt_.watchTime;
  if (!mapBuilt_) rebuildMap(now);  // the final map exists even if nothing was learnt
  if (now < state_.watchUntil) {
    state_.watchRegion = -1;
    enter(PlannerPhase::Watch, relearns_.empty() || relearns_.back().relearntAt != now
                                   ? "every color had its turn: watching the light"
                                   : "every color relearnt: watching the light");
  } else {
    enter(PlannerPhase::Done, "all colors had their turn");
  }
}

WalkCommand Planner::watch(const Tick& t) {
  if (t.now >= state_.watchUntil) {
    enter(PlannerPhase::Done, "watch time over");
    return t.hold();
  }
  const std::vector<bool> known = knownColors();
  if (state_.watchRegion < 0) {
    // The next view: the known-color region with the least evidence so far that a
    // pose can see (refinement then adds evidence where the map has had least,
    // e.g. a goal after its color was learnt from a beacon band).
    std::vector<int> order;
    for (size_t ri = 0; ri < regions_.size(); ++ri)
      if (known[regions_[ri].colorIndex] && world_.objects[regions_[ri].objectIndex].landmark())
        order.push_back(static_cast<int>(ri));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return regionEvidence_[a] < regionEvidence_[b]; });
    for (int ri : order) {
      const TargetChoice tc = bestTargetPose(regions_[ri].colorIndex, t.est, known, ri);
      if (!tc.ok) continue;
      state_.watchRegion = ri;
      state_.targetPose = tc.pose;
      state_.targetHead = tc.head;
      state_.path = planPath(t.est);
      state_.waypoint = 0;
      state_.watchLooking = false;
      if (state_.path.empty()) continue;
      state_.lastEvent = "watching: walking to view " + world_.objects[regions_[ri].objectIndex].id;
      state_.phaseFrames = 0;
      return walk(t.est);
    }
    // Nothing to walk to: stand and scan.
    return t.look(HeadAngles{1.2 * std::sin(0.8 * t.now), -0.2});
  }
  if (!state_.watchLooking) {
    const double dist = std::hypot(state_.targetPose.x - t.est.x, state_.targetPose.y - t.est.y);
    const double e = std::abs(wrapAngle(state_.targetPose.theta - t.est.theta));
    if (dist < opt_.arriveDistance && e < opt_.arriveAngle) {
      state_.watchLooking = true;
      state_.phaseFrames = 0;
      return t.look(state_.targetHead);
    }
    if (state_.phaseFrames > 30 * 30) state_.watchRegion = -1;  // 30 s without arriving: another view
    return walk(t.est);
  }
  // At the view: a second of frames for refinement and the monitor, then the next view.
  if (state_.phaseFrames >= 30) {
    ++regionEvidence_[state_.watchRegion];  // even if no frame qualified: do not come back at once
    state_.watchRegion = -1;
  }
  return t.look(state_.targetHead);
}

}  // namespace cp
