#include "chromaplan/run/static_learning.hpp"

#include <opencv2/imgproc.hpp>

#include "chromaplan/color/segment.hpp"
#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/plan/learnability.hpp"

namespace cp {

std::vector<Frame> readStaticFrames(FrameSource& src, int maxFrames) {
  std::vector<Frame> frames;
  Frame f;
  while (static_cast<int>(frames.size()) < maxFrames && src.next(f)) {
    if (!f.image.empty()) frames.push_back(f);
    f = Frame{};
  }
  return frames;
}

StaticLearnResult learnStatic(const World& world, FrameSource& src, const CameraPose& pose, const PlannerOptions& opt,
                              int maxFrames) {
  return learnStaticFrames(world, readStaticFrames(src, maxFrames), src.intrinsics(), pose, opt);
}

StaticLearnResult learnStaticFrames(const World& world, const std::vector<Frame>& frames,
                                    const CameraIntrinsics& intrinsics, const CameraPose& pose,
                                    const PlannerOptions& opt) {
  StaticLearnResult res;
  for (const auto& c : world.colors) res.models.add(c.name, color::Rgb{c.display[0], c.display[1], c.display[2]});
  res.framesRead = static_cast<int>(frames.size());
  for (const auto& n : world.schedule.colors) {
    ColorProgress p;
    p.name = n;
    p.colorIndex = world.colorIndex(n);
    res.colors.push_back(p);
  }
  if (frames.empty()) {
    for (auto& p : res.colors) p.failure = "the camera delivered no frames";
    return res;
  }
  const Camera cam(intrinsics, pose);
  const std::vector<PlacedRegion> regions = world.placedRegions();
  const ModelProjection mp = projectModel(world, cam);
  std::vector<bool> known(world.colors.size(), false);
  size_t next = 0;
  cv::Mat labels;
  // Passes: each learns every color that has become learnable; stop when a pass learns nothing.
  for (bool progress = true; progress;) {
    progress = false;
    for (auto& p : res.colors) {
      if (p.learnt) continue;
      int best = -1, bestArea = opt.search.minArea - 1;
      for (size_t ri = 0; ri < regions.size(); ++ri) {
        if (!regionLearnable(world, regions, static_cast<int>(ri), p.colorIndex, known)) continue;
        const int a = mp.visibleArea(static_cast<int>(ri));
        if (a > bestArea) {
          bestArea = a;
          best = static_cast<int>(ri);
        }
      }
      if (best < 0) {
        p.failure = "no learnable region of this color is visible from the camera pose";
        continue;
      }
      cv::Mat expected = world.objects[regions[best].objectIndex].kind == ObjectKind::Carpet
                             ? mp.maskOfColor(p.colorIndex)
                             : mp.maskOfRegion(best);
      const auto label = static_cast<color::Label>(p.colorIndex + 1);
      ++p.attempts;
      for (int k = 0; k < opt.learnFrames; ++k) {
        const Frame& fr = frames[next++ % frames.size()];
        color::segment(res.map, fr.image, labels);
        CandidateRegion c = findTargetRegion(fr.image, labels, expected, opt.search);
        if (!c.found) {
          p.failure = "target region not found: " + c.reason;
          continue;
        }
        color::LearnResult lr = color::learnGaussParams(res.models, label, fr.image, c.mask, opt.learn);
        p.pixelsAccepted += lr.accepted;
        p.pixelsCandidate += lr.candidate;
        ++p.framesUsed;
      }
      if (res.models.at(label).stats.count() == 0) continue;
      color::buildColorMap(res.models, res.map);
      const Frame& fr = frames[next++ % frames.size()];
      cv::Mat core;
      cv::erode(expected, core, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
      if (color::isValid(res.map, fr.image, core, label, opt.validFraction)) {
        p.learnt = p.valid = true;
        p.failure.clear();
        known[p.colorIndex] = true;
        progress = true;
      } else {
        color::removeFromMap(res.models, label, res.map);
        res.models.at(label).stats.reset();
        p.failure = "Valid() failed: the expected region is not labelled with the learnt color";
      }
    }
  }
  return res;
}

}  // namespace cp
