// Files a learning run writes: the color map in every export format, the color
// statistics, the plan, the trajectory and a Markdown report. Every file is
// written atomically; `learn` writes them into a StagedDirectory so the set is
// committed as one.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/run/learning_run.hpp"

namespace cp {

// The color-map files of a run: every registry format with a run file name
// (color_formats.hpp), in table order.
std::vector<std::string> colorMapExportFiles();
// Every file a learning run may write into its directory: the color maps,
// run.cplog, plan.json, trajectory.csv, trajectory.png, report.md and summary.json.
std::vector<std::string> runOutputFiles();
// The same plus learnt_<color>.png for each of the world's colors (run_pictures.hpp).
std::vector<std::string> runOutputFiles(const World& world);

// Writes every colorMapExportFiles() entry with its format's run options (for
// example .col writes colors without a UT Austin Villa number as UNDEFINED)
// and returns the paths written. Each format's notes go to `notes`, prefixed
// by the file name.
std::vector<std::string> writeColorMapExports(const std::string& dir, const color::MapBundle& bundle,
                                              std::vector<std::string>* notes = nullptr);

void writeTrajectoryCsv(const std::string& path, const std::vector<TrajectoryPoint>& t);
void writePlanJson(const std::string& path, const std::vector<PlanEvent>& plan);
// `pictures`: image files beside the report to embed (writeRunPictures' result).
// `schedule`: the changes of light the run was given; with any, or with relearn
// episodes, the report has a "Light changes" section.
std::string learnReport(const World& world, const LearnRunResult& r, const std::string& illumination, uint64_t seed,
                        const std::vector<std::string>& pictures = {},
                        const std::vector<IlluminationChange>& schedule = {});
// summary.json's light-change fields: "illumination_schedule" (the changes given),
// "light_changes" (one per change that began within the run: t, preset, ramp,
// detected, detected_at_s, detection_delay_s, relearning_time_s, relearnt),
// "relearns" (every episode: detected_at_s, trigger, relearnt_at_s, relearnt, failed)
// and "false_alarms" (episodes that answer no change).
nlohmann::json lightChangeJson(const std::vector<IlluminationChange>& schedule, const LearnRunResult& r);
// One line per color: time to learn, frames used, pixels accepted, validity.
std::string colorTable(const std::vector<ColorProgress>& colors);

}  // namespace cp
