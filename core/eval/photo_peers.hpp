// Peer classifiers for the real-photo benchmark, each fitted to the same
// labelled YCbCr samples and turned into a 128^3 color map, so that they are
// scored exactly like chromaplan's own maps. They are yardsticks, not product
// models: their job is to say how good a color map from these pixels can be.
#pragma once

#include <cstdint>
#include <vector>

#include "chromaplan/color/color_map.hpp"

namespace cp {

// Labelled pixels: ycbcr[3*i..3*i+2] has label[i] in 1..classes.
struct LabelledSamples {
  int classes = 0;
  std::vector<uint8_t> ycbcr;
  std::vector<color::Label> label;
  size_t size() const { return label.size(); }
};

// Gaussian naive Bayes with class priors estimated from the samples
// (independent channels; what scikit-learn's GaussianNB fits). Labels every cell.
void buildNaiveBayesMap(const LabelledSamples& s, color::ColorMap& map);

// Quadratic discriminant (full covariance per class) with class priors. Labels every cell.
void buildQdaMap(const LabelledSamples& s, color::ColorMap& map);

// OpenCV's cv::ml::NormalBayesClassifier (full covariance, no priors), evaluated
// at every cell centre.
void buildOpenCvNormalBayesMap(const LabelledSamples& s, color::ColorMap& map);

// 3D histogram classifier: counts per class in 64^3 bins (4 code values a side),
// summed over the 3x3x3 neighbourhood; a bin takes the class with the largest
// sum, and stays unknown (0) where no sample fell nearby.
void buildHistogramMap(const LabelledSamples& s, color::ColorMap& map);

}  // namespace cp
