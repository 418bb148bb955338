#include "chromaplan/run/run_outputs.hpp"

#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/run/light_change.hpp"
#include "chromaplan/run/run_pictures.hpp"
#include "chromaplan/run/unknown_start.hpp"
#include "chromaplan/world/illumination_schedule.hpp"

#include "chromaplan/util/atomic_file.hpp"

namespace cp {

std::vector<std::string> colorMapExportFiles() {
  std::vector<std::string> names;
  for (const color::ColorFormat& f : color::colorFormats())
    if (!f.runFile.empty() && f.encode) names.push_back(f.runFile);
  return names;
}

std::vector<std::string> runOutputFiles() {
  std::vector<std::string> names = colorMapExportFiles();
  for (const char* f : {"run.cplog", "plan.json", "trajectory.csv", "trajectory.png", "report.md", "summary.json"})
    names.push_back(f);
  return names;
}

std::vector<std::string> runOutputFiles(const World& world) {
  std::vector<std::string> names = runOutputFiles();
  for (const auto& c : world.colors) names.push_back(learntFrameFileName(c.name));
  return names;
}

std::vector<std::string> writeColorMapExports(const std::string& dir, const color::MapBundle& b,
                                              std::vector<std::string>* notes) {
  std::vector<std::string> out;
  for (const color::ColorFormat& f : color::colorFormats()) {
    if (f.runFile.empty() || !f.encode) continue;
    const color::Encoded e = f.encode(b, f.runOptions);
    const std::string path = dir + "/" + f.runFile;
    writeFileAtomic(path, e.bytes.data(), e.bytes.size());
    out.push_back(path);
    if (notes)
      for (const std::string& n : e.notes) notes->push_back(f.runFile + ": " + n);
  }
  return out;
}

void writeTrajectoryCsv(const std::string& path, const std::vector<TrajectoryPoint>& t) {
  std::ostringstream ss;
  ss << "t,true_x,true_y,true_theta,est_x,est_y,est_theta,odo_x,odo_y,odo_theta,phase,color\n";
  ss << std::setprecision(6);
  for (const auto& p : t)
    ss << p.t << ',' << p.truth.x << ',' << p.truth.y << ',' << p.truth.theta << ',' << p.estimate.x << ','
       << p.estimate.y << ',' << p.estimate.theta << ',' << p.odometry.x << ',' << p.odometry.y << ','
       << p.odometry.theta << ',' << p.phase << ',' << p.color << '\n';
  writeFileAtomic(path, ss.str());
}

void writePlanJson(const std::string& path, const std::vector<PlanEvent>& plan) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& e : plan) {
    nlohmann::json j = {{"t", e.t}, {"phase", e.phase}, {"color", e.color}, {"event", e.event}};
    if (!e.target.empty()) {
      j["target"] = e.target;
      j["target_pose"] = {e.targetPose.x, e.targetPose.y, e.targetPose.theta};
    }
    arr.push_back(j);
  }
  writeFileAtomic(path, arr.dump(1) + "\n");
}

std::string colorTable(const std::vector<ColorProgress>& colors) {
  std::ostringstream ss;
  ss << std::left << std::setw(10) << "color" << std::setw(8) << "learnt" << std::setw(7) << "valid" << std::right
     << std::setw(14) << "time (s)" << std::setw(8) << "frames" << std::setw(10) << "pixels"
     << "  note\n";
  for (const auto& c : colors) {
    ss << std::left << std::setw(10) << c.name << std::setw(8) << (c.learnt ? "yes" : "no") << std::setw(7)
       << (c.valid ? "yes" : "no") << std::right << std::setw(14) << std::fixed << std::setprecision(1)
       << (c.learnt ? c.timeToLearn : 0.0) << std::setw(8) << c.framesUsed << std::setw(10) << c.pixelsAccepted << "  "
       << c.failure << "\n";
  }
  return ss.str();
}

nlohmann::json lightChangeJson(const std::vector<IlluminationChange>& schedule, const LearnRunResult& r) {
  nlohmann::json changes = nlohmann::json::array();
  const std::vector<LightChangeOutcome> outcomes = matchLightChanges(r.lightChanges, r.relearns);
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const LightChangeOutcome& o = outcomes[i];
    nlohmann::json j = {{"t", o.changeAt},          {"detected", o.episode >= 0},   {"relearnt", o.relearnt},
                        {"detected_at_s", nullptr}, {"detection_delay_s", nullptr}, {"relearning_time_s", nullptr}};
    // lightChanges lists the schedule's first changes, in order.
    if (i < schedule.size()) j["preset"] = schedule[i].preset, j["ramp"] = schedule[i].ramp;
    if (o.episode >= 0) {
      j["detected_at_s"] = r.relearns[o.episode].detectedAt;
      j["detection_delay_s"] = o.detectionDelay;
    }
    if (o.relearnTime >= 0) j["relearning_time_s"] = o.relearnTime;
    changes.push_back(j);
  }
  nlohmann::json episodes = nlohmann::json::array();
  for (const auto& e : r.relearns)
    episodes.push_back({{"detected_at_s", e.detectedAt},
                        {"trigger", e.trigger},
                        {"relearnt_at_s", e.relearntAt >= 0 ? nlohmann::json(e.relearntAt) : nlohmann::json()},
                        {"relearnt", e.relearnt},
                        {"failed", e.failed}});
  return {{"illumination_schedule", scheduleToJson(schedule)},
          {"light_changes", changes},
          {"relearns", episodes},
          {"false_alarms", falseAlarms(r.lightChanges, r.relearns)}};
}

namespace {

std::string lightChangeSection(const std::vector<IlluminationChange>& schedule, const LearnRunResult& r) {
  std::ostringstream md;
  md << std::fixed << std::setprecision(1);
  md << "\n## Light changes\n\n";
  if (schedule.empty()) {
    md << "No change of light was scheduled.\n";
  } else {
    md << "| change at (s) | to | ramp (s) | began within the run | detected at (s) | detection delay (s) | "
          "relearning time (s) | every color relearnt and valid |\n|---|---|---|---|---|---|---|---|\n";
    const std::vector<LightChangeOutcome> outcomes = matchLightChanges(r.lightChanges, r.relearns);
    for (size_t i = 0; i < schedule.size(); ++i) {
      const IlluminationChange& c = schedule[i];
      md << "| " << c.t << " | " << c.preset << " | " << c.ramp << " | ";
      if (i >= outcomes.size()) {
        md << "no (the run ended at " << r.robotTime << " s) | | | | |\n";
        continue;
      }
      const LightChangeOutcome& o = outcomes[i];
      md << "yes | ";
      if (o.episode < 0) {
        md << "not detected | | | no |\n";
        continue;
      }
      md << r.relearns[o.episode].detectedAt << " | " << o.detectionDelay << " | ";
      if (o.relearnTime >= 0)
        md << o.relearnTime;
      else
        md << "not within the run";
      md << " | " << (o.relearnt ? "yes" : "no") << " |\n";
    }
  }
  if (!r.relearns.empty()) {
    md << "\nRelearn episodes (the old map stayed in use until each color's new model validated):\n\n"
          "| detected at (s) | trigger | relearnt at (s) | relearnt | failed |\n|---|---|---|---|---|\n";
    for (const auto& e : r.relearns) {
      std::string ok, failed;
      for (const auto& n : e.relearnt) ok += (ok.empty() ? "" : ", ") + n;
      for (const auto& n : e.failed) failed += (failed.empty() ? "" : ", ") + n;
      md << "| " << e.detectedAt << " | " << e.trigger << " | ";
      if (e.relearntAt >= 0)
        md << e.relearntAt;
      else
        md << "not within the run";
      md << " | " << ok << " | " << failed << " |\n";
    }
  }
  md << "\nFalse alarms (episodes that answer no change): " << falseAlarms(r.lightChanges, r.relearns) << "\n";
  return md.str();
}

}  // namespace

std::string learnReport(const World& world, const LearnRunResult& r, const std::string& illumination, uint64_t seed,
                        const std::vector<std::string>& pictures, const std::vector<IlluminationChange>& schedule) {
  std::ostringstream md;
  md << "# chromaplan learning run\n\n";
  md << "- world: `" << world.name << "`" << (world.description.empty() ? "" : " — " + world.description) << "\n";
  md << "- illumination: `" << illumination << "`"
     << (schedule.empty() ? "" : ", then changes " + formatIlluminationSchedule(schedule)) << ", seed " << seed << "\n";
  md << "- result: **" << (r.success ? "success: every color learnt and valid" : "incomplete") << "**"
     << (r.interrupted ? " (interrupted)" : "") << "\n";
  md << "- robot time: " << std::fixed << std::setprecision(1) << r.robotTime
     << " s (the paper: under 300 s); wall time " << std::setprecision(2) << r.wallSeconds << " s ("
     << std::setprecision(0) << (r.wallSeconds > 0 ? r.robotTime / r.wallSeconds : 0) << "x real time)\n";
  md << "- frames: " << r.frames << " (" << r.images << " with images), slip events: " << r.slipEvents
     << ", blocked by walls or objects: " << r.blockedEvents << " times (" << std::setprecision(1) << r.blockedSeconds
     << " s), recoveries: " << r.recoveries << " (re-localizations: " << r.relocalizations << ")\n";
  md << std::setprecision(3) << "- final pose: true (" << r.finalTruth.x << ", " << r.finalTruth.y << ", "
     << r.finalTruth.theta << "), estimated (" << r.finalEstimate.x << ", " << r.finalEstimate.y << ", "
     << r.finalEstimate.theta << ")\n\n";
  md << "## Colors\n\n| color | learnt | valid | time to learn (s) | frames | pixels accepted | pixels offered | note "
        "|\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : r.colors)
    md << "| " << c.name << " | " << (c.learnt ? "yes" : "no") << " | " << (c.valid ? "yes" : "no") << " | "
       << std::setprecision(1) << (c.learnt ? c.timeToLearn : 0.0) << " | " << c.framesUsed << " | " << c.pixelsAccepted
       << " | " << c.pixelsCandidate << " | " << c.failure << " |\n";
  if (!pictures.empty()) {
    md << "\n## Pictures\n\n";
    for (const std::string& p : pictures)
      md << "!["
         << (p == "trajectory.png" ? std::string("trajectory: true, estimated and odometry paths, view poses, "
                                                 "where each color was learnt")
                                   : p.substr(0, p.size() - 4))
         << "](" << p << ")\n\n";
  }
  if (!schedule.empty() || !r.relearns.empty()) md << lightChangeSection(schedule, r);
  if (r.unknownStart) md << unknownStartSection(r);
  md << "\n## Plan\n\n| t (s) | phase | color | target | event |\n|---|---|---|---|---|\n";
  for (const auto& e : r.plan)
    if (e.phase == "plan-target" || e.phase == "walk" || e.phase == "learn" || e.phase == "select-color" ||
        e.phase == "done" || e.phase == "rotate" || e.phase == "relocalize" || e.phase == "bootstrap")
      md << "| " << std::setprecision(1) << e.t << " | " << e.phase << " | " << e.color << " | " << e.target << " | "
         << e.event << " |\n";
  return md.str();
}

}  // namespace cp
