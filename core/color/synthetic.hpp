// Synthetic model sets and images for tests, benchmarks and simulation: pixel
// values drawn from the colors' own Gaussians, so results can be checked
// against known ground truth.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "chromaplan/color/color_model.hpp"

namespace cp::color {

// Five robot-soccer colors (green, white, orange, pink, blue) with plausible
// YCbCr means and spreads, each as if learnt from 5000 pixels.
ColorModelSet soccerModelSet();

// n colors with means uniform in [20, 235] and sigmas uniform in [1, 25].
ColorModelSet randomModelSet(int n, uint32_t seed);

// One YCbCr pixel sample from a color's Gaussian (floored variance), clamped to 0..255.
cv::Vec3b samplePixel(const ColorModelSet& set, Label label, cv::RNG& rng);

// A YCbCr scene: a field-colored floor (label 1), then random rectangles and
// discs of every color and some grey clutter (label 0 in truth). truth gets the
// label each pixel was drawn from.
cv::Mat syntheticScene(const ColorModelSet& set, cv::Size size, uint32_t seed, cv::Mat* truth = nullptr);

}  // namespace cp::color
