// TargetRegionFound(Color): find the image region whose size and shape match the
// region the world model projects at the estimated pose. The target color is
// still unknown, so candidates are grown from seeds by color homogeneity
// (flood fill on a lightly smoothed image), never entering pixels the current
// color map already labels, and scored against the expected mask.
#pragma once

#include <opencv2/core.hpp>

namespace cp {

struct TargetSearchOptions {
  int seedStep = 5;          // pixels between seeds inside the expected mask
  double searchRadius = 24;  // extra seeds and tolerated shift around the expected box (pixels)
  int maxSeeds = 48;
  // Flood-fill tolerance between neighbouring pixels (floating range), 8-bit units.
  int lumaDiff = 7, chromaDiff = 4;
  int minArea = 40;        // smallest expected region worth learning from (pixels)
  double minScore = 0.40;  // score threshold for "found" (see scoreCandidate)
  // Homogeneity of the accepted candidate (8-bit units, 1 sd over its pixels):
  // chroma varies little over one colored surface even with vignetting; luma may
  // vary more (shading, vignetting) on large regions.
  double maxChromaSd = 9.0, maxLumaSd = 30.0;
};

struct CandidateRegion {
  bool found = false;
  double score = 0;
  cv::Rect box;          // candidate bounding box
  cv::Rect expectedBox;  // projected region's bounding box
  int area = 0;          // candidate pixels
  int expectedArea = 0;  // projected visible pixels
  cv::Mat mask;          // CV_8UC1 pixels to learn from (eroded candidate), empty if not found
  std::string reason;    // why not found
};

// ycbcr: CV_8UC3; knownLabels: CV_8UC1 segmentation by the current map (nonzero = a
// known color); expectedMask: CV_8UC1 projected visible pixels of the target region.
CandidateRegion findTargetRegion(const cv::Mat& ycbcr, const cv::Mat& knownLabels, const cv::Mat& expectedMask,
                                 const TargetSearchOptions& opt = {});

// Score in [0,1] of a candidate (box, area) against the expected (box, area):
// product of width, height and fill-ratio agreement and a shift penalty.
double scoreCandidate(const cv::Rect& box, int area, const cv::Rect& expectedBox, int expectedArea,
                      double searchRadius);

}  // namespace cp
