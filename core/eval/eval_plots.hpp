// Plots for `eval --report`, drawn with OpenCV (no GL), written next to the
// Markdown and embedded in it: success per world, and the distributions of the
// localization error and of the segmentation gap to the supervised (HLabel) map.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "chromaplan/eval/evaluation.hpp"

namespace cp {

// Horizontal bars per world: checked success and self-certified rate.
cv::Mat plotSuccessPerWorld(const std::vector<TrialResult>& trials);
// Histograms of the position error (cm) per test pose, learnt map against HLabel.
cv::Mat plotLocalizationError(const std::vector<TrialResult>& trials);
// Histogram of HLabel accuracy minus learnt-map accuracy per trial (points).
cv::Mat plotSegmentationGap(const std::vector<TrialResult>& trials);

// The plot files for a report at `reportPath` (e.g. out/eval.md ->
// out/eval_success.png, ...), in the order writeEvalPlots writes them.
std::vector<std::string> evalPlotPaths(const std::string& reportPath);
// Writes the three plots atomically; returns the Markdown that embeds them
// (paths relative to the report).
std::string writeEvalPlots(const std::vector<TrialResult>& trials, const std::string& reportPath);

}  // namespace cp
