#include "chromaplan/run/unknown_start.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

#include "chromaplan/plan/path_planner.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/util/math.hpp"

namespace cp {

Pose2 randomLegalStart(const World& world, uint64_t seed) {
  const PathPlanner paths(world);
  double halfX = world.field.length / 2 + world.field.border, halfY = world.field.width / 2 + world.field.border;
  for (const auto& r : world.placedRegions())
    if (world.objects[r.objectIndex].kind == ObjectKind::Carpet) {
      // The carpet's extent, as localization bounds its cloud (paths.free checks the edge too).
      halfX = std::max(std::abs(r.u.x()) * r.width, std::abs(r.v.x()) * r.height) / 2;
      halfY = std::max(std::abs(r.u.y()) * r.width, std::abs(r.v.y()) * r.height) / 2;
      break;
    }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-halfX, halfX), uy(-halfY, halfY), ut(-kPi, kPi);
  for (int i = 0; i < 100000; ++i) {
    const Pose2 p{ux(rng), uy(rng), ut(rng)};
    if (paths.free(Eigen::Vector2d(p.x, p.y), paths.robotRadius())) return p;
  }
  throw InputError(world.name + ": no legal start pose (no free place on the carpet for the robot)");
}

namespace {

bool off(double exy, double eth) {
  return exy > 0.5 || eth > kPi / 4;
}

}  // namespace

FixOutcome fixOutcome(const LearnRunResult& r) {
  FixOutcome o;
  const BootstrapState& b = r.bootstrap;
  o.fixTime = b.fixAt;
  o.fixed = b.fixAt >= 0;
  for (const auto& h : b.hypotheses) o.ambiguous |= h.alive;
  o.switches = static_cast<int>(b.switches.size());
  if (o.fixed) {
    // The trajectory point nearest the fix (kept at 10 Hz).
    const TrajectoryPoint* best = nullptr;
    for (const auto& p : r.trajectory)
      if (!best || std::abs(p.t - b.fixAt) < std::abs(best->t - b.fixAt)) best = &p;
    if (best) {
      o.errorXY = std::hypot(best->truth.x - b.fixPose.x, best->truth.y - b.fixPose.y);
      o.errorTheta = std::abs(wrapAngle(best->truth.theta - b.fixPose.theta));
      o.wrongMode = off(o.errorXY, o.errorTheta);
    }
  }
  o.finalWrongMode = off(std::hypot(r.finalTruth.x - r.finalEstimate.x, r.finalTruth.y - r.finalEstimate.y),
                         std::abs(wrapAngle(r.finalTruth.theta - r.finalEstimate.theta)));
  return o;
}

nlohmann::json unknownStartJson(const LearnRunResult& r) {
  const BootstrapState& b = r.bootstrap;
  const FixOutcome o = fixOutcome(r);
  nlohmann::json j = {{"time_to_first_fix_s", o.fixed ? nlohmann::json(o.fixTime) : nlohmann::json(nullptr)},
                      {"chosen_mode", {b.fixPose.x, b.fixPose.y, b.fixPose.theta * 180 / kPi}},
                      {"modes_at_fix", b.modesAtFix},
                      {"geometry_symmetric", b.symmetric},
                      {"ambiguous_at_end", o.ambiguous},
                      // A single pose is claimed only when no other hypothesis survived.
                      {"pose_claimed", o.fixed && !o.ambiguous},
                      {"settled_at_s", b.settledAt >= 0 ? nlohmann::json(b.settledAt) : nlohmann::json(nullptr)},
                      {"fix_error_m", o.errorXY},
                      {"fix_error_deg", o.errorTheta < 0 ? -1.0 : o.errorTheta * 180 / kPi},
                      {"fix_wrong_mode", o.wrongMode},
                      {"final_wrong_mode", o.finalWrongMode},
                      {"note", b.note},
                      {"chosen_pixels_explained", b.chosenAgree},
                      {"chosen_pixels_contradicted", b.chosenDisagree}};
  nlohmann::json hyps = nlohmann::json::array();
  for (const auto& h : b.hypotheses)
    hyps.push_back({{"pose_at_fix", {h.poseAtFix.x, h.poseAtFix.y, h.poseAtFix.theta * 180 / kPi}},
                    {"weight_at_fix", h.weightAtFix},
                    {"from_symmetry", h.symmetry},
                    {"was_chosen", h.wasChosen},
                    {"alive", h.alive},
                    {"pixels_explained", h.agree},
                    {"pixels_contradicted", h.disagree},
                    {"chosen_pixels_explained", h.chosenAgree},
                    {"chosen_pixels_contradicted", h.chosenDisagree},
                    {"dropped", h.dropped}});
  j["hypotheses"] = hyps;
  nlohmann::json sw = nlohmann::json::array();
  for (const auto& s : b.switches)
    sw.push_back({{"t", s.t}, {"why", s.why}, {"relabelled", s.relabelled}, {"relearnt", s.relearnt}});
  j["mode_switches"] = sw;
  nlohmann::json cc = nlohmann::json::array();
  for (const auto& c : b.contradicted)
    cc.push_back({{"t", c.t},
                  {"color", c.color},
                  {"labelled_pixels", c.pixels},
                  {"share_on_its_regions", c.onRegion},
                  {"relearnt", c.relearnt}});
  j["colors_contradicted"] = cc;
  return j;
}

std::string unknownStartSection(const LearnRunResult& r) {
  const BootstrapState& b = r.bootstrap;
  const FixOutcome o = fixOutcome(r);
  std::ostringstream md;
  md << std::fixed << std::setprecision(2);
  md << "\n## Unknown start\n\n";
  md << "The planner was not told the start pose: it learnt the floor and line colors without a pose, then "
        "localized globally from lines and walls.\n\n";
  if (o.fixed)
    md << "- first confident fix: **" << std::setprecision(1) << o.fixTime << " s** of robot time";
  else
    md << "- first confident fix: **none** (" << b.note << ")";
  md << std::setprecision(2) << "; chosen mode (" << b.fixPose.x << ", " << b.fixPose.y << ", " << std::setprecision(0)
     << b.fixPose.theta * 180 / kPi << " deg) of " << b.modesAtFix << " mode(s)\n";
  md << std::setprecision(2);
  if (!b.switches.empty())
    md << std::setprecision(2) << "- after " << b.switches.size() << " mode switch(es) the run ended at ("
       << r.finalEstimate.x << ", " << r.finalEstimate.y << ", " << std::setprecision(0)
       << r.finalEstimate.theta * 180 / kPi << " deg)\n";
  if (o.errorXY >= 0)
    md << "- the fix against the simulator's truth: " << o.errorXY << " m, " << std::setprecision(1)
       << o.errorTheta * 180 / kPi << " deg" << (o.wrongMode ? " — **a wrong mode**" : "") << "\n";
  md << "- lines and walls " << (b.symmetric ? "are" : "are not") << " symmetric under a turn of the field\n";
  for (const auto& h : b.hypotheses)
    md << std::setprecision(2) << "- hypothesis (" << h.poseAtFix.x << ", " << h.poseAtFix.y << ", "
       << std::setprecision(0) << h.poseAtFix.theta * 180 / kPi << " deg at the fix"
       << (h.wasChosen  ? ", the mode used before a switch"
           : h.symmetry ? ", the geometry's symmetry"
                        : ", a mode of the scan search")
       << "): " << (h.alive ? "never contradicted" : "dropped: " + h.dropped) << "\n";
  for (const auto& s : b.switches) {
    md << std::setprecision(1) << "- **mode switch** at " << s.t << " s: " << s.why << ".";
    for (const auto& x : s.relabelled) md << " Relabelled " << x << ".";
    for (const auto& x : s.relearnt) md << " Relearnt " << x << ".";
    md << "\n";
  }
  for (const auto& c : b.contradicted)
    md << std::setprecision(1) << "- **color contradicted** at " << c.t << " s: " << c.pixels << " pixels labelled "
       << c.color << ", " << std::setprecision(0) << 100 * c.onRegion << "% of them on a modelled " << c.color
       << " region under the pose in use: forgotten"
       << (c.relearnt ? " and relearnt" : " (it had been relearnt once): not kept") << "\n";
  if (o.ambiguous)
    md << "- **ambiguous**: at the end another pose still explains everything learnt, so no single pose is "
          "claimed; the estimate is the chosen mode's, and the colors are reported under it\n";
  else if (b.settledAt >= 0)
    md << std::setprecision(1) << "- the mode was settled at " << b.settledAt << " s (no other hypothesis left)\n";
  return md.str();
}

}  // namespace cp
