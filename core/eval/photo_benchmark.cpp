#include "chromaplan/eval/photo_benchmark.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <sstream>

#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/labelled_learning.hpp"
#include "chromaplan/color/learn.hpp"
#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/eval/photo_peers.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp {

namespace fs = std::filesystem;
using color::ColorMap;
using color::Label;

namespace {

std::vector<std::string> readList(const std::string& path) {
  if (!fs::is_regular_file(path)) throw InputError(path + ": file not found (a list of frame names, one a line)");
  std::vector<std::string> out;
  std::istringstream in(readFileText(path));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (line.find('/') != std::string::npos)
      throw InputError(path + ": line " + std::to_string(n) + ": a frame name, not a path: '" + line + "'");
    out.push_back(line);
  }
  if (out.empty()) throw InputError(path + ": lists no frames");
  return out;
}

struct Photo {
  std::string name;
  cv::Mat ycbcr, mask;
};

Photo readPhoto(const PhotoDataset& d, const std::string& name) {
  Photo p;
  p.name = name;
  p.ycbcr = color::toYcbcr(color::readImageBgr((fs::path(d.dir) / "images" / name).string()));
  p.mask = color::readLabelMask((fs::path(d.dir) / "masks" / name).string(), p.ycbcr.size());
  return p;
}

// Colors in order of first mention in the class list, and mask value -> label.
struct ClassTable {
  std::vector<std::string> colors;
  std::array<Label, 256> labelOf{};  // 0: not a listed class
};

ClassTable classTable(const PhotoBenchmarkOptions& opt) {
  ClassTable t;
  for (const auto& [value, name] : opt.classes) {
    if (value < 1 || value > 255)
      throw InputError("photo benchmark: mask value " + std::to_string(value) + " out of 1..255");
    auto it = std::find(t.colors.begin(), t.colors.end(), name);
    if (it == t.colors.end()) it = t.colors.insert(t.colors.end(), name);
    t.labelOf[value] = static_cast<Label>(it - t.colors.begin() + 1);
  }
  return t;
}

// chromaplan's labelled-pixel learner: LearnGaussParams per color in label order
// over every train frame, then UpdateColorMap (what `learn-regions --mask` does).
void buildChromaplanMap(const std::vector<Photo>& train, const ClassTable& t, const color::LearnOptions& learn,
                        const color::ModelParams& params, ColorMap& map) {
  color::ColorModelSet set;
  set.params = params;
  for (const auto& name : t.colors) set.add(name, color::defaultDisplayColor(name));
  for (size_t k = 1; k <= t.colors.size(); ++k)
    for (const Photo& p : train) {
      cv::Mat mask(p.mask.size(), CV_8UC1);
      for (int i = 0; i < static_cast<int>(p.mask.total()); ++i)
        mask.data[i] = t.labelOf[p.mask.data[i]] == k ? 255 : 0;
      color::learnGaussParams(set, static_cast<Label>(k), p.ycbcr, mask, learn);
    }
  color::buildColorMap(set, map);
}

// learn-regions' labelled-pixel learner (core/color/labelled_learning): every
// labelled pixel, a model per color chosen by held-out likelihood unless
// forced, priors from the pixel counts; `othersValue` >= 0 adds those pixels
// as the negative class (what `--classes 6=unknown` does).
void buildLabelledMap(const std::vector<Photo>& train, const ClassTable& t, int othersValue,
                      const color::LabelledLearnOptions& opt, ColorMap& map, std::string& chosen) {
  color::LabelledInput in;
  in.colors = t.colors;
  for (const auto& name : t.colors) in.display.push_back(color::defaultDisplayColor(name));
  in.samples.resize(t.colors.size() + 1);
  for (size_t f = 0; f < train.size(); ++f) {
    const Photo& p = train[f];
    for (size_t k = 0; k <= t.colors.size(); ++k) {
      cv::Mat mask(p.mask.size(), CV_8UC1);
      for (int i = 0; i < static_cast<int>(p.mask.total()); ++i) {
        const uint8_t v = p.mask.data[i];
        mask.data[i] = (k ? t.labelOf[v] == k : othersValue >= 0 && v == othersValue) ? 255 : 0;
      }
      color::addMaskedFolds(p.ycbcr, mask, static_cast<int>(f), static_cast<int>(train.size()), in.samples[k]);
    }
  }
  color::LabelledLearnResult r = color::learnFromLabelledPixels(in, opt);
  map = r.map;
  chosen.clear();
  for (const auto& c : r.colors) {
    if (!chosen.empty()) chosen += ", ";
    chosen += c.name + " " + color::modelKindName(c.kind) +
              (c.kind == color::ModelKind::kMixture ? "(" + std::to_string(c.components) + ")" : "");
    char buf[64];
    std::snprintf(buf, sizeof buf, " (prior %.3f)", c.prior);
    chosen += buf;
  }
}

PhotoFrameScore scoreFrame(const ColorMap& map, const Photo& p, const ClassTable& t, int othersValue,
                           PhotoMethodScore& m) {
  PhotoFrameScore f;
  f.frame = p.name;
  for (int i = 0; i < static_cast<int>(p.mask.total()); ++i) {
    const uint8_t v = p.mask.data[i];
    const uint8_t* px = p.ycbcr.data + 3 * i;
    const Label got = map.lookup(px[0], px[1], px[2]);
    if (const Label want = t.labelOf[v]) {
      const std::string& name = t.colors[want - 1];
      ++f.scored;
      ++m.classPixels[name];
      if (want == 1) f.hasField = true;
      if (got == want) ++f.correct, ++m.classCorrect[name];
    } else if (othersValue >= 0 && v == othersValue) {
      ++f.others;
      if (got == 0) ++f.othersUnlabelled;
    }
  }
  return f;
}

}  // namespace

int64_t PhotoMethodScore::scored() const {
  int64_t n = 0;
  for (const auto& f : frames) n += f.scored;
  return n;
}

double PhotoMethodScore::accuracy() const {
  int64_t n = 0, c = 0;
  for (const auto& f : frames) n += f.scored, c += f.correct;
  return n ? static_cast<double>(c) / static_cast<double>(n) : 0.0;
}

double PhotoMethodScore::recall(const std::string& color) const {
  const auto n = classPixels.find(color);
  if (n == classPixels.end() || n->second == 0) return 0.0;
  const auto k = classCorrect.find(color);
  return k == classCorrect.end() ? 0.0 : static_cast<double>(k->second) / static_cast<double>(n->second);
}

double PhotoMethodScore::meanRecall() const {
  double sum = 0;
  for (const auto& [color, n] : classPixels) sum += recall(color);
  return classPixels.empty() ? 0.0 : sum / static_cast<double>(classPixels.size());
}

double PhotoMethodScore::othersUnlabelled(bool noFieldOnly) const {
  int64_t n = 0, u = 0;
  for (const auto& f : frames)
    if (!noFieldOnly || !f.hasField) n += f.others, u += f.othersUnlabelled;
  return n ? static_cast<double>(u) / static_cast<double>(n) : 0.0;
}

PhotoDataset loadPhotoDataset(const std::string& dir) {
  if (!fs::is_directory(dir))
    throw InputError(dir + ": not a directory (expected images/, masks/, train.txt, test.txt)");
  PhotoDataset d;
  d.dir = dir;
  d.train = readList((fs::path(dir) / "train.txt").string());
  d.test = readList((fs::path(dir) / "test.txt").string());
  for (const auto* list : {&d.train, &d.test})
    for (const auto& name : *list)
      for (const char* sub : {"images", "masks"})
        if (!fs::is_regular_file(fs::path(dir) / sub / name))
          throw InputError((fs::path(dir) / sub / name).string() + ": file not found (listed in train.txt/test.txt)");
  return d;
}

PhotoBenchmarkResult runPhotoBenchmark(const PhotoDataset& data, const PhotoBenchmarkOptions& opt) {
  const ClassTable t = classTable(opt);
  PhotoBenchmarkResult r;
  r.dataset = data.dir;
  r.colors = t.colors;
  std::vector<Photo> train, test;
  const size_t trainFrames =
      opt.trainFrames > 0 ? std::min<size_t>(opt.trainFrames, data.train.size()) : data.train.size();
  for (size_t i = 0; i < trainFrames; ++i) train.push_back(readPhoto(data, data.train[i]));
  for (const auto& n : data.test) test.push_back(readPhoto(data, n));

  LabelledSamples samples;
  samples.classes = static_cast<int>(t.colors.size());
  for (const Photo& p : train)
    for (int i = 0; i < static_cast<int>(p.mask.total()); ++i)
      if (const Label k = t.labelOf[p.mask.data[i]]) {
        samples.ycbcr.insert(samples.ycbcr.end(), p.ycbcr.data + 3 * i, p.ycbcr.data + 3 * i + 3);
        samples.label.push_back(k);
      }
  r.trainPixels = static_cast<int64_t>(samples.size());
  if (samples.size() == 0) throw InputError(data.dir + ": the train masks hold no pixel of the listed classes");

  color::LearnOptions paperLearn;  // the paper's rule: reject pixels within 3.5 sigma of earlier colors
  color::ModelParams paperParams;  // unknown bound 3.5

  struct Method {
    std::string name;
    std::string description;
    std::function<void(ColorMap&)> build;
  };
  color::LabelledLearnOptions autoModels;  // learn-regions' defaults
  auto forced = [](color::ModelKind k) {
    color::LabelledLearnOptions o;
    o.forceAll = k;
    return o;
  };
  std::string chosen;  // the models the last labelled-pixel run chose
  std::vector<Method> methods = {
      {"chromaplan",
       "learn-regions: every labelled pixel, a model per color by held-out likelihood, priors from the "
       "pixel counts, no unknown bound",
       [&](ColorMap& m) { buildLabelledMap(train, t, -1, autoModels, m, chosen); }},
  };
  if (opt.othersValue >= 0)
    methods.push_back({"chromaplan, others as unknown",
                       "the same, with the 'others' pixels as negative samples (--classes 6=unknown)",
                       [&](ColorMap& m) { buildLabelledMap(train, t, opt.othersValue, autoModels, m, chosen); }});
  if (opt.allVariants) {
    for (color::ModelKind k : {color::ModelKind::kIndependent, color::ModelKind::kFull, color::ModelKind::kMixture,
                               color::ModelKind::kHistogram}) {
      static const std::map<color::ModelKind, std::string> names = {
          {color::ModelKind::kIndependent, "chromaplan, --model independent"},
          {color::ModelKind::kFull, "chromaplan, --model full"},
          {color::ModelKind::kMixture, "chromaplan, --model mixture"},
          {color::ModelKind::kHistogram, "chromaplan, --model histogram"}};
      methods.push_back({names.at(k), "learn-regions with every color forced to this kind",
                         [&, k](ColorMap& m) { buildLabelledMap(train, t, -1, forced(k), m, chosen); }});
    }
    for (double bound : {3.5, 4.5})
      for (int others : {-1, opt.othersValue}) {
        if (others < 0 && others != -1) continue;  // no 'others' value in this dataset
        const std::string name = "chromaplan" + std::string(others >= 0 ? ", others as unknown" : "") +
                                 ", --unknown-bound " + std::to_string(bound).substr(0, 3);
        methods.push_back({name, "learn-regions with this unknown bound", [&, bound, others](ColorMap& m) {
                             color::LabelledLearnOptions o;
                             o.unknownBound = bound;
                             buildLabelledMap(train, t, others, o, m, chosen);
                           }});
      }
  }
  const std::vector<Method> peers = {
      {"paper's rule (learn-regions before)",
       "independent-channel Gaussians, equal priors, 3.5 sigma rejection of earlier colors' pixels, 3.5 sigma "
       "unknown bound",
       [&](ColorMap& m) { buildChromaplanMap(train, t, paperLearn, paperParams, m); }},
      {"Gaussian naive Bayes", "independent channels, class priors from the pixel counts",
       [&](ColorMap& m) { buildNaiveBayesMap(samples, m); }},
      {"QDA", "full-covariance Gaussians with class priors", [&](ColorMap& m) { buildQdaMap(samples, m); }},
      {"OpenCV NormalBayesClassifier", "full covariance, no priors (cv::ml)",
       [&](ColorMap& m) { buildOpenCvNormalBayesMap(samples, m); }},
      {"3D histogram", "64^3 bins, 3x3x3 neighbourhood vote, empty neighbourhood unknown",
       [&](ColorMap& m) { buildHistogramMap(samples, m); }},
  };
  methods.insert(methods.end(), peers.begin(), peers.end());
  for (const Method& method : methods) {
    PhotoMethodScore s;
    s.method = method.name;
    s.description = method.description;
    ColorMap map;
    const auto t0 = std::chrono::steady_clock::now();
    chosen.clear();
    method.build(map);
    s.models = chosen;
    s.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    for (const Photo& p : test) s.frames.push_back(scoreFrame(map, p, t, opt.othersValue, s));
    r.methods.push_back(std::move(s));
  }
  return r;
}

std::string photoBenchmarkMarkdown(const PhotoBenchmarkResult& r) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1);
  o << "| method | accuracy | worst frame |";
  for (const auto& c : r.colors) o << " " << c << " recall |";
  o << " mean recall | others unlabelled | others unlabelled, frames without field | fit + map (ms) |\n|---|---|---|";
  for (size_t i = 0; i < r.colors.size(); ++i) o << "---|";
  o << "---|---|---|---|\n";
  for (const auto& m : r.methods) {
    const PhotoFrameScore* worst = nullptr;
    for (const auto& f : m.frames)
      if (f.scored && (!worst || f.correct * worst->scored < worst->correct * f.scored)) worst = &f;
    o << "| " << m.method << " | " << 100 * m.accuracy() << "% | ";
    if (worst) o << worst->frame << " " << 100.0 * worst->correct / worst->scored << "%";
    o << " |";
    for (const auto& c : r.colors) o << " " << 100 * m.recall(c) << "% |";
    o << " " << 100 * m.meanRecall() << "% | " << 100 * m.othersUnlabelled(false) << "% | "
      << 100 * m.othersUnlabelled(true) << "% | " << std::setprecision(0) << m.buildMs << std::setprecision(1)
      << " |\n";
  }
  o << "\nModels chosen (kind per class, prior):\n";
  for (const auto& m : r.methods)
    if (!m.models.empty()) o << "- " << m.method << ": " << m.models << "\n";
  return o.str();
}

}  // namespace cp
