// Per-color density models for learning from labelled pixels, where the pixels
// are the truth (a user's mask) rather than the planner's guess. Every model is
// a proper density over YCbCr code values (units: code values^-3), so held-out
// log-likelihoods of different kinds compare, and so priors can weight them.
//
//   kIndependent  one Gaussian, independent channels (the paper's Eq. 2)
//   kFull         one Gaussian, full covariance (Cb and Cr move together under
//                 white balance, Y and chroma under saturation)
//   kMixture      2-4 full-covariance Gaussians fitted by EM (a field lit by
//                 several lamps, shadowed and sunlit carpet)
//   kHistogram    counts in 64^3 bins of 4 code values, smoothed by a binomial
//                 kernel and mixed 2% with the full Gaussian so that no colour
//                 has zero density (any shape, needs many samples)
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "chromaplan/color/color_samples.hpp"

namespace cp::color {

enum class ModelKind : uint8_t { kIndependent, kFull, kMixture, kHistogram };

std::string modelKindName(ModelKind k);             // "independent", "full", "mixture", "histogram"
ModelKind parseModelKind(const std::string& name);  // throws InputError naming the accepted names

struct FitOptions {
  // Smallest eigenvalue of every covariance (code values^2): the same floor as
  // ModelParams::varianceFloor, so a near-constant patch is not a spike.
  double varianceFloor = 2.25;
  int mixtureComponents = 3;  // 2..4
  int emIterations = 60;      // stops earlier once the log-likelihood gain per sample < 1e-6
};

// The smallest sample counts a kind is fitted from (below: InputError naming the kind).
int64_t minSamples(ModelKind k, int mixtureComponents = 3);

class DensityModel {
 public:
  // Throws InputError ("... needs N samples, has M") when s is too small for k.
  static DensityModel fit(ModelKind k, const WeightedSamples& s, const FitOptions& opt = {});

  ModelKind kind() const { return kind_; }
  int components() const { return static_cast<int>(gauss_.size()); }
  // log p(y, cb, cr).
  double logDensity(double y, double cb, double cr) const;
  // Mean log-likelihood per pixel of `s` (weights = counts).
  double meanLogLikelihood(const WeightedSamples& s) const;

  // The overall moments of the fitted samples (what ColorModel.stats keeps).
  const std::array<double, 3>& mean() const { return mean_; }
  const std::array<double, 3>& variance() const { return var_; }

 private:
  struct Gauss {
    double logWeightNorm;        // log(weight) - 1.5 log(2 pi) - 0.5 log det(cov)
    std::array<double, 3> mean;  // code values
    std::array<double, 9> prec;  // inverse covariance, row-major
  };
  double gaussLog(const Gauss& g, double y, double cb, double cr) const;

  ModelKind kind_ = ModelKind::kIndependent;
  std::vector<Gauss> gauss_;
  std::vector<float> histLog_;  // kHistogram: log density per 64^3 bin, before the Gaussian mix
  double histWeightLog_ = 0;    // log of the histogram's share of the mixture
  std::array<double, 3> mean_{}, var_{};
};

}  // namespace cp::color
