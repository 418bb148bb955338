#include "chromaplan/eval/eval_plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>

#include "chromaplan/color/file_io.hpp"

namespace cp {

namespace {

const cv::Scalar kInk(40, 40, 40), kLearnt(200, 90, 20), kReference(60, 160, 60), kGrid(225, 225, 225);

void text(cv::Mat& img, const std::string& s, cv::Point p, double scale = 0.45, const cv::Scalar& c = kInk) {
  cv::putText(img, s, p, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
}

std::string fmt(const char* f, double v) {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// A histogram of one or two series over [0, maxValue) in `bins` bins, with axes, ticks and a legend.
cv::Mat histogram(const std::string& title, const std::string& xLabel, double lo, double hi, int bins,
                  const std::vector<std::pair<std::string, std::vector<double>>>& series,
                  const std::vector<cv::Scalar>& colors) {
  const int w = 640, h = 360, left = 60, right = 20, top = 50, bottom = 50;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<std::vector<int>> counts(series.size(), std::vector<int>(bins, 0));
  int peak = 1;
  for (size_t s = 0; s < series.size(); ++s)
    for (double v : series[s].second) {
      const int b = std::clamp(static_cast<int>(std::floor((v - lo) / (hi - lo) * bins)), 0, bins - 1);
      peak = std::max(peak, ++counts[s][b]);
    }
  const int pw = w - left - right, ph = h - top - bottom;
  for (int k = 0; k <= 4; ++k) {
    const int y = top + ph - ph * k / 4;
    cv::line(img, {left, y}, {left + pw, y}, kGrid);
    text(img, std::to_string(peak * k / 4), {8, y + 4}, 0.4);
  }
  const double bw = static_cast<double>(pw) / bins;
  for (size_t s = 0; s < series.size(); ++s)
    for (int b = 0; b < bins; ++b) {
      if (!counts[s][b]) continue;
      const int x0 = left + static_cast<int>(b * bw + s * bw / series.size());
      const int x1 = left + static_cast<int>(b * bw + (s + 1) * bw / series.size()) - 1;
      const int y = top + ph - static_cast<int>(static_cast<double>(ph) * counts[s][b] / peak);
      cv::rectangle(img, {x0, y}, {std::max(x0, x1), top + ph}, colors[s], cv::FILLED);
    }
  cv::line(img, {left, top + ph}, {left + pw, top + ph}, kInk);
  cv::line(img, {left, top}, {left, top + ph}, kInk);
  for (int k = 0; k <= 5; ++k) {
    const int x = left + pw * k / 5;
    cv::line(img, {x, top + ph}, {x, top + ph + 4}, kInk);
    text(img, fmt("%.3g", lo + (hi - lo) * k / 5), {x - 10, top + ph + 18}, 0.4);
  }
  text(img, xLabel + (series.empty() ? "" : " (values beyond the axis are in the last bin)"), {left, h - 10}, 0.42);
  text(img, title, {left, 22}, 0.55);
  int lx = left;
  for (size_t s = 0; s < series.size(); ++s) {
    cv::rectangle(img, {lx, 32}, {lx + 14, 42}, colors[s], cv::FILLED);
    const std::string label = series[s].first + " (n = " + std::to_string(series[s].second.size()) + ")";
    text(img, label, {lx + 20, 42}, 0.42);
    lx += 40 + 8 * static_cast<int>(label.size());
  }
  text(img, "count", {8, top - 8}, 0.4);
  return img;
}

std::vector<double> positionErrorsCm(const std::vector<TrialResult>& trials, PoseErrorStats TrialResult::*which) {
  std::vector<double> out;
  for (const TrialResult& t : trials) {
    const PoseErrorStats& s = t.*which;
    for (size_t i = 0; i < s.ex.size() && i < s.ey.size(); ++i) out.push_back(100 * std::hypot(s.ex[i], s.ey[i]));
  }
  return out;
}

}  // namespace

cv::Mat plotSuccessPerWorld(const std::vector<TrialResult>& trials) {
  std::map<std::string, std::pair<int, int>> checked, certified;  // world -> (yes, all)
  for (const TrialResult& t : trials) {
    auto& c = checked[t.world];
    c.first += t.success, ++c.second;
    auto& s = certified[t.world];
    s.first += t.selfCertified, ++s.second;
  }
  const int rowH = 22, left = 170, w = 640, top = 60;
  const int h = top + rowH * std::max<int>(1, static_cast<int>(checked.size())) + 40;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  const int pw = w - left - 60;
  for (int k = 0; k <= 4; ++k) {
    const int x = left + pw * k / 4;
    cv::line(img, {x, top - 5}, {x, h - 35}, kGrid);
    text(img, std::to_string(25 * k) + "%", {x - 12, h - 18}, 0.4);
  }
  int row = 0;
  for (const auto& [world, c] : checked) {
    const int y = top + row * rowH;
    const auto& s = certified[world];
    const double fc = static_cast<double>(c.first) / c.second, fs = static_cast<double>(s.first) / s.second;
    cv::rectangle(img, {left, y}, {left + static_cast<int>(pw * fs), y + 8}, kReference, cv::FILLED);
    cv::rectangle(img, {left, y + 9}, {left + static_cast<int>(pw * fc), y + 17}, kLearnt, cv::FILLED);
    text(img, world.size() > 22 ? world.substr(0, 21) + "~" : world, {8, y + 15}, 0.42);
    text(img, std::to_string(c.first) + "/" + std::to_string(c.second), {left + pw + 8, y + 15}, 0.4);
    ++row;
  }
  text(img, "Success per world", {8, 22}, 0.55);
  cv::rectangle(img, {8, 32}, {22, 42}, kReference, cv::FILLED);
  text(img, "self-certified", {28, 42}, 0.42);
  cv::rectangle(img, {150, 32}, {164, 42}, kLearnt, cv::FILLED);
  text(img, "checked against ground truth (right: count)", {170, 42}, 0.42);
  return img;
}

cv::Mat plotLocalizationError(const std::vector<TrialResult>& trials) {
  return histogram("Localization error at the test poses", "position error (cm)", 0, 60, 20,
                   {{"learnt map", positionErrorsCm(trials, &TrialResult::locLearnt)},
                    {"HLabel map", positionErrorsCm(trials, &TrialResult::locHLabel)}},
                   {kLearnt, kReference});
}

cv::Mat plotSegmentationGap(const std::vector<TrialResult>& trials) {
  std::vector<double> gap;
  for (const TrialResult& t : trials)
    if (t.segLearnt.scored() && t.segHLabel.scored())
      gap.push_back(100 * (t.segHLabel.accuracy() - t.segLearnt.accuracy()));
  return histogram("Segmentation gap to the supervised map", "HLabel accuracy minus learnt accuracy (points)", -5, 45,
                   25, {{"trials", gap}}, {kLearnt});
}

std::vector<std::string> evalPlotPaths(const std::string& reportPath) {
  const std::filesystem::path p(reportPath);
  const std::string stem = (p.parent_path() / p.stem()).string();
  return {stem + "_success.png", stem + "_localization.png", stem + "_segmentation_gap.png"};
}

std::string writeEvalPlots(const std::vector<TrialResult>& trials, const std::string& reportPath) {
  const std::vector<std::string> paths = evalPlotPaths(reportPath);
  const cv::Mat plots[3] = {plotSuccessPerWorld(trials), plotLocalizationError(trials), plotSegmentationGap(trials)};
  const char* titles[3] = {"success per world", "localization error", "segmentation gap to HLabel"};
  std::string md = "\n## Plots\n\n";
  for (int i = 0; i < 3; ++i) {
    color::writeImageFile(paths[i], plots[i]);
    md += "![" + std::string(titles[i]) + "](" + std::filesystem::path(paths[i]).filename().string() + ")\n\n";
  }
  return md;
}

}  // namespace cp
