// Scoring a color map against ground truth on a set of frames, per color:
// recall (of the pixels that are truly color c, the share the map labels c) and
// precision (of the pixels the map labels c, the share that truly are c), and
// the ground-truth check that turns a self-certified run into a verified one.
// The scored pixels are each frame's ROI (see scoringRoi); label 0 is
// background/unknown and must stay unknown.
#pragma once

#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/robot/camera.hpp"
#include "chromaplan/world/world.hpp"

namespace cp {

// One frame with ground truth. `roi` marks the scored pixels; `seed` and `pose`
// say where the frame came from (its render seed and true robot pose), so a
// reference map's training frames can be shown to differ from the scored ones.
struct DriveFrame {
  cv::Mat image, labels, roi;
  uint64_t seed = 0;
  Pose2 pose;
};

// The scored pixels of a frame seen by `camera`: "on the field and/or below the
// horizon" (the paper's wording), i.e. every pixel the world model covers
// (carpet, lines, walls, goals, beacons, grown by 2 px for their borders) and
// every pixel below the horizon. Background below the horizon (the room's
// floor, clutter) is scored too: a map must leave it unknown.
cv::Mat scoringRoi(const World& world, const Camera& camera);

struct ColorScore {
  std::string color;
  int64_t truth = 0;      // scored pixels whose ground truth is this color
  int64_t predicted = 0;  // scored pixels the map labels with this color
  int64_t correct = 0;    // both
  // The predicted pixels that are not this color, by what they truly are (a palette
  // color's name, or "background"): what a precision below the check consists of.
  std::map<std::string, int64_t> falseFrom;
  // The true pixels the map does not label with this color, by what it labels them (a
  // palette color's name, or "unknown" for label 0): what a recall below the check consists of.
  std::map<std::string, int64_t> missedAs;
  double recall() const { return truth ? static_cast<double>(correct) / truth : 0.0; }
  double precision() const { return predicted ? static_cast<double>(correct) / predicted : 0.0; }
};

struct MapScore {
  int64_t pixels = 0, correct = 0;  // all scored pixels; those whose label equals the truth
  std::vector<ColorScore> colors;   // the schedule's colors, in schedule order
  bool scored() const { return pixels > 0; }
  double accuracy() const { return pixels ? static_cast<double>(correct) / pixels : 0.0; }
  // Mean recall over the colors with at least one true pixel (0 if none has).
  double meanRecall() const;
  void add(const MapScore& o);  // pools counts, matching colors by name (worlds may differ)
};

// Scores `map` on `frames` for the schedule colors of `world`.
MapScore scoreMap(const World& world, const color::ColorMap& map, const std::vector<DriveFrame>& frames);

// The ground-truth check of one learnt color.
struct ColorCheck {
  static constexpr double kMinRecall = 0.8, kMinPrecision = 0.8;
  static constexpr int64_t kMinPixels = 500;
  enum class Verdict { Pass, Fail, Unchecked };  // Unchecked: fewer than kMinPixels true pixels
  std::string color;
  int64_t pixels = 0;
  double recall = 0, precision = 0;
  Verdict verdict = Verdict::Unchecked;
};
std::vector<ColorCheck> checkColors(const MapScore& score);

// A trial's outcome against ground truth. NotScored: no frames were scored
// (--no-localization). Unchecked: no color failed but one had too few pixels to
// tell; it is not a success.
enum class CheckOutcome { Verified, NotVerified, Unchecked, NotScored };
CheckOutcome checkOutcome(const MapScore& score);
const char* toString(CheckOutcome c);
CheckOutcome checkOutcomeFromString(const std::string& s, const std::string& where);  // throws InputError

}  // namespace cp
