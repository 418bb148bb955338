// Learning a color map from labelled pixels (a user's masks or rectangles).
// Unlike planned learning, where the candidate region is a guess and the paper
// rejects pixels close to earlier colors, these pixels are the truth: every one
// is used, each color gets the density model that predicts its own held-out
// pixels best, and classes are weighted by their priors.
//
// A cell of the 128^3 map gets
//   argmax_k  log prior_k + log p_k(cell centre)
// over the colors whose model puts the cell inside its unknown bound, and over
// the negative class (pixels marked `unknown`) if there is one; it stays 0 if
// the negative class wins or no color qualifies. The bound depends on the
// likelihood only, never on the priors, so a rare color is not cut back:
//  - Gaussian kinds: Mahalanobis distance <= D (the planner's bound, default 3.5);
//  - mixture and histogram: log p_k >= the level below which lie the same share
//    of the color's own pixels as a Gaussian's pixels beyond D sigma
//    (1 - chi2_3(D^2) = 0.66% for D = 3.5), measured on its training pixels;
//  - then widened by what the held-out pixels need: pixels of new frames lie
//    further out than the fitted ones, so the level is lowered until a model
//    fitted without the held-out pixels loses no larger share of them.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/color_model.hpp"
#include "chromaplan/color/color_samples.hpp"
#include "chromaplan/color/density_model.hpp"

namespace cp::color {

struct LabelledLearnOptions {
  // Kind per color name; colors not listed choose by held-out likelihood.
  std::map<std::string, ModelKind> forcedKind;
  std::optional<ModelKind> forceAll;  // every color (forcedKind still wins)
  enum class Priors { kCounts, kEqual, kGiven } priors = Priors::kCounts;
  std::map<std::string, double> givenPriors;  // kGiven: every class (and "unknown" if used), > 0; normalised
  // D (<= 0 or inf: no bound). None by default, as in the paper's map: on real
  // photos a bound fitted to a few frames cuts off much of the next frame's
  // field (docs/results/real-photos.md); negative samples keep what must stay
  // unlabelled at 0 instead. A bound remains the way to label 0 what is far
  // from every model when no negative samples exist.
  double unknownBound = 0;
  // > 0: the paper's rule, for when the regions are guesses: a color's pixels
  // within this many sigma of an earlier color's independent Gaussian are dropped.
  double rejectDistance = 0;
  FitOptions fit;
};

// The held-out mean log-likelihood of one candidate (NaN: too few pixels to fit it).
struct CandidateScore {
  ModelKind kind;
  int components = 1;
  double heldOutLogLikelihood;
};

struct LabelledColorReport {
  std::string name;  // "unknown" for the negative class
  uint64_t pixels = 0, rejected = 0;
  double prior = 0;
  ModelKind kind = ModelKind::kIndependent;
  int components = 1;
  bool forced = false;
  std::string choice;  // why this kind: "forced", "held-out likelihood", "too few held-out pixels"
  std::vector<CandidateScore> candidates;
  double boundWidening = 0;  // log-density the bound was lowered by for the held-out pixels
};

struct LabelledLearnResult {
  ColorModelSet set;                                // stats = overall moments of each color's pixels (display, export)
  ColorMap map;                                     // authoritative: what the models label
  std::vector<LabelledColorReport> colors;          // label order, then the negative class if any
  std::vector<std::optional<DensityModel>> models;  // index k - 1: label k (none: too few pixels)
  double fitMs = 0, mapMs = 0;
};

struct LabelledInput {
  std::vector<std::string> colors;     // label order
  std::vector<Rgb> display;            // same size as colors
  std::vector<FoldedSamples> samples;  // index 0: negative ("unknown") pixels, k: label k
};

// Throws InputError naming the color when a forced kind cannot be fitted or a
// given prior is missing or not positive. A color with fewer than
// minSamples(kIndependent) pixels stays out of the map (report.pixels says so).
LabelledLearnResult learnFromLabelledPixels(const LabelledInput& in, const LabelledLearnOptions& opt);

// One class of a density map: label 0 is the negative class (no bound).
struct DensityMapClass {
  const DensityModel* model;
  double logPrior;
  double level;  // log-density bound (-inf: none)
  Label label;
};
// Every cell centre to the class with the highest log prior + log density among
// the negative class and the colors whose density there is >= their level;
// 0 where the negative class wins or no color qualifies. Exact ties keep the
// class listed first.
void buildDensityMap(const std::vector<DensityMapClass>& classes, ColorMap& map);

// Chi-square with 3 degrees of freedom: P(d^2 <= x) for a Gaussian's own pixels.
double chi2Cdf3(double x);

}  // namespace cp::color
