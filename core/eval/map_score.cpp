#include "chromaplan/eval/map_score.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "chromaplan/color/segment.hpp"
#include "chromaplan/perception/model_projection.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp {

cv::Mat scoringRoi(const World& world, const Camera& camera) {
  cv::Mat onField = projectModel(world, camera).regionIds != 0;
  cv::dilate(onField, onField, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  return belowHorizonMask(camera) | onField;
}

double MapScore::meanRecall() const {
  double sum = 0;
  int n = 0;
  for (const auto& c : colors)
    if (c.truth > 0) sum += c.recall(), ++n;
  return n ? sum / n : 0.0;
}

void MapScore::add(const MapScore& o) {
  for (const auto& c : o.colors) {
    auto it = std::find_if(colors.begin(), colors.end(), [&](const ColorScore& m) { return m.color == c.color; });
    if (it == colors.end()) {
      colors.push_back(c);
      continue;
    }
    it->truth += c.truth;
    it->predicted += c.predicted;
    it->correct += c.correct;
    for (const auto& [truth, n] : c.falseFrom) it->falseFrom[truth] += n;
    for (const auto& [label, n] : c.missedAs) it->missedAs[label] += n;
  }
  pixels += o.pixels;
  correct += o.correct;
}

MapScore scoreMap(const World& world, const color::ColorMap& map, const std::vector<DriveFrame>& frames) {
  MapScore s;
  // Palette label -> index into s.colors (-1: not learnt, counts only towards accuracy).
  std::vector<int> slot(world.colors.size() + 1, -1);
  for (const auto& name : world.schedule.colors) {
    slot[world.colorIndex(name) + 1] = static_cast<int>(s.colors.size());
    s.colors.emplace_back().color = name;
  }
  // falseBy[slot][true label], missedBy[slot][predicted label]: counted per label, named once at the end.
  std::vector<std::vector<int64_t>> falseBy(s.colors.size(), std::vector<int64_t>(256, 0)), missedBy = falseBy;
  cv::Mat pred;
  for (const auto& f : frames) {
    color::segment(map, f.image, pred);
    for (int y = 0; y < pred.rows; ++y) {
      const uint8_t* p = pred.ptr<uint8_t>(y);
      const uint8_t* g = f.labels.ptr<uint8_t>(y);
      const uint8_t* r = f.roi.ptr<uint8_t>(y);
      for (int x = 0; x < pred.cols; ++x) {
        if (!r[x]) continue;
        ++s.pixels;
        const bool same = p[x] == g[x];
        s.correct += same;
        const int sg = g[x] < slot.size() ? slot[g[x]] : -1, sp = p[x] < slot.size() ? slot[p[x]] : -1;
        if (sg >= 0) ++s.colors[sg].truth, s.colors[sg].correct += same, missedBy[sg][p[x]] += !same;
        if (sp >= 0) ++s.colors[sp].predicted, falseBy[sp][g[x]] += !same;
      }
    }
  }
  auto name = [&](size_t l, const char* none) {
    return l == 0 || l > world.colors.size() ? std::string(none) : world.colors[l - 1].name;
  };
  for (size_t k = 0; k < s.colors.size(); ++k)
    for (size_t l = 0; l < 256; ++l) {
      if (falseBy[k][l]) s.colors[k].falseFrom[name(l, "background")] += falseBy[k][l];
      if (missedBy[k][l]) s.colors[k].missedAs[name(l, "unknown")] += missedBy[k][l];
    }
  return s;
}

std::vector<ColorCheck> checkColors(const MapScore& score) {
  std::vector<ColorCheck> out;
  for (const auto& c : score.colors) {
    ColorCheck k{c.color, c.truth, c.recall(), c.precision()};
    if (c.truth < ColorCheck::kMinPixels)
      k.verdict = ColorCheck::Verdict::Unchecked;
    else
      k.verdict = k.recall >= ColorCheck::kMinRecall && k.precision >= ColorCheck::kMinPrecision
                      ? ColorCheck::Verdict::Pass
                      : ColorCheck::Verdict::Fail;
    out.push_back(k);
  }
  return out;
}

CheckOutcome checkOutcome(const MapScore& score) {
  if (!score.scored()) return CheckOutcome::NotScored;
  bool unchecked = false;
  for (const auto& k : checkColors(score)) {
    if (k.verdict == ColorCheck::Verdict::Fail) return CheckOutcome::NotVerified;
    unchecked |= k.verdict == ColorCheck::Verdict::Unchecked;
  }
  return unchecked ? CheckOutcome::Unchecked : CheckOutcome::Verified;
}

const char* toString(CheckOutcome c) {
  switch (c) {
    case CheckOutcome::Verified:
      return "verified";
    case CheckOutcome::NotVerified:
      return "not verified";
    case CheckOutcome::Unchecked:
      return "unchecked";
    case CheckOutcome::NotScored:
      break;
  }
  return "not scored";
}

CheckOutcome checkOutcomeFromString(const std::string& s, const std::string& where) {
  for (CheckOutcome c :
       {CheckOutcome::Verified, CheckOutcome::NotVerified, CheckOutcome::Unchecked, CheckOutcome::NotScored})
    if (s == toString(c)) return c;
  throw InputError(where + ": unknown check outcome '" + s + "' (verified, not verified, unchecked, not scored)");
}

}  // namespace cp
