// The real-photo benchmark: learn colors from the labelled train photos of a
// dataset (images/ + masks/ + train.txt/test.txt, as assets/samples/hulks-spl),
// score the test photos, and run the peer classifiers in the same run, so that
// every figure is measured on the same pixels with the same scoring.
//
// Every method produces a 128^3 color map (the product's output), and every
// test pixel is labelled through it.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "chromaplan/color/color_map.hpp"

namespace cp {

struct PhotoDataset {
  std::string dir;
  std::vector<std::string> train, test;  // file names, same in images/ and masks/
};

// Reads DIR/train.txt and DIR/test.txt; checks that every listed image and mask exists.
PhotoDataset loadPhotoDataset(const std::string& dir);

struct PhotoBenchmarkOptions {
  // Mask value -> color name; every other value is ignored, except othersValue.
  std::map<int, std::string> classes = {{1, "green"}, {2, "white"}, {4, "white"}};
  // Mask value of pixels that should stay unlabelled (audience, boards); -1: none.
  int othersValue = 6;
  size_t trainFrames = 0;    // > 0: learn from only the first N frames of train.txt (learning curve)
  bool allVariants = false;  // also every forced model kind and the unbounded map
};

struct PhotoFrameScore {
  std::string frame;
  int64_t scored = 0, correct = 0;  // pixels of the listed classes
  int64_t others = 0, othersUnlabelled = 0;
  bool hasField = false;  // any pixel of the first listed class
};

struct PhotoMethodScore {
  std::string method;
  std::string description;
  std::string models;  // chromaplan rows: the model and prior each class got
  double buildMs = 0;  // fitting + map construction (wall, one run)
  std::vector<PhotoFrameScore> frames;
  std::map<std::string, int64_t> classPixels, classCorrect;  // per color name

  int64_t scored() const;
  double accuracy() const;                          // pixel-weighted over the test frames
  double recall(const std::string& color) const;    // of that color's test pixels, labelled as it
  double meanRecall() const;                        // over the colors, unweighted
  double othersUnlabelled(bool noFieldOnly) const;  // fraction of 'others' pixels labelled 0
};

struct PhotoBenchmarkResult {
  std::string dataset;
  int64_t trainPixels = 0;
  std::vector<std::string> colors;
  std::vector<PhotoMethodScore> methods;
};

PhotoBenchmarkResult runPhotoBenchmark(const PhotoDataset& data, const PhotoBenchmarkOptions& opt = {});

std::string photoBenchmarkMarkdown(const PhotoBenchmarkResult& r);

}  // namespace cp
