// `chromaplan score`: segmentation accuracy of a color map against a
// hand-labelled mask (per-class precision/recall, overall accuracy).
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/util/errors.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

using namespace cp::color;

const char* kHelp =
    "usage: chromaplan score MAP IMAGE --labels MASK.png --classes 1=green,2=white,4=white,... [--json]\n"
    "\n"
    "Segments IMAGE through MAP and compares with MASK (8-bit, same size).\n"
    "  --classes V=NAME,...  mask value V is ground truth for map color NAME; several\n"
    "                        values may name one color (one row); the names\n"
    "                        'unknown'/'background' mean label 0 (pixels that should\n"
    "                        stay unlabelled). `chromaplan masks MASK` lists the values.\n"
    "Mask value 0 and values not listed are ignored (not scored).\n"
    "precision(c) = correct c / predicted c, recall(c) = correct c / true c,\n"
    "accuracy = correct / scored pixels; a scored pixel predicted as a color not\n"
    "in --classes counts as wrong.\n"
    "Then a confusion matrix over the scored pixels (rows: truth, one per color of\n"
    "--classes; columns: predicted unknown, each color of --classes, and 'other' =\n"
    "any other color of the map) and the predicted pixels per label of the map, so\n"
    "that 'nothing was predicted' (all unknown) and 'all wrong' look different.\n"
    "  --json                print one JSON object instead of the tables\n"
    "  --ycbcr CONV          override the map's YCbCr convention\n";

// One row of the confusion matrix: a color of --classes with every mask value naming it.
struct TruthClass {
  std::string name;
  int label = 0;  // map label; 0 = should stay unknown
  std::vector<int> values;
};

// The confusion matrix's columns: unknown, each --classes color, then 'other'
// (every map color not in --classes; always present so the JSON shape is fixed).
struct Columns {
  std::vector<std::string> names;
  int of[256];  // map label -> column
};

Columns columnsFor(const std::vector<TruthClass>& truth) {
  Columns c;
  c.names.push_back(cp::color::kUnknownClass);
  for (const TruthClass& t : truth)
    if (t.label != 0) c.names.push_back(t.name);
  c.names.push_back("other");
  std::fill(std::begin(c.of), std::end(c.of), static_cast<int>(c.names.size()) - 1);
  c.of[0] = 0;
  int col = 1;
  for (const TruthClass& t : truth)
    if (t.label != 0) c.of[t.label] = col++;
  return c;
}

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv, {"labels", "classes", "ycbcr"}, {"json"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  if (args.positional().size() != 2) throw cp::cli::UsageError("expected MAP IMAGE");
  if (!args.has("labels") || !args.has("classes")) throw cp::cli::UsageError("--labels and --classes are required");
  const MapBundle b = loadCpmap(args.positional()[0]);
  const std::string imagePath = args.positional()[1];
  const cv::Mat bgr = readImageBgr(imagePath);
  const cv::Mat mask = readLabelMask(*args.get("labels"), bgr.size());
  // parseClassList refuses value 0 and returns kUnknownClass for 'unknown'/'background'.
  const auto classes = parseClassList(*args.get("classes"), "--classes");

  // mask value -> row of `truth`; -1 = ignored. Values naming one color share a row.
  int rowOf[256];
  std::fill(std::begin(rowOf), std::end(rowOf), -1);
  std::vector<TruthClass> truth;
  for (const auto& [value, className] : classes) {
    const std::string& name = className;  // a lambda may not capture a structured binding in C++17
    auto it = std::find_if(truth.begin(), truth.end(), [&](const TruthClass& t) { return t.name == name; });
    if (it == truth.end()) {
      const int label = name == kUnknownClass ? 0 : b.set.find(name);
      if (name != kUnknownClass && !label)
        throw cp::InputError("--classes: '" + name + "' is not a color of " + args.positional()[0]);
      truth.push_back({name, label, {}});
      it = truth.end() - 1;
    }
    it->values.push_back(value);
    rowOf[value] = static_cast<int>(it - truth.begin());
  }
  const YcbcrConvention conv = args.has("ycbcr") ? parseConvention(*args.get("ycbcr")) : b.set.convention;
  const cv::Mat pred = segment(b.map, toYcbcr(bgr, ChannelOrder::kBgr, conv));
  const Columns cols = columnsFor(truth);

  std::vector<std::vector<int64_t>> confusion(truth.size(), std::vector<int64_t>(cols.names.size(), 0));
  std::vector<int64_t> tp(truth.size(), 0), actual(truth.size(), 0), predicted(256, 0);
  int64_t total = 0, correct = 0, ignored = 0;
  for (int y = 0; y < pred.rows; ++y)
    for (int x = 0; x < pred.cols; ++x) {
      const int r = rowOf[mask.at<uint8_t>(y, x)];
      if (r < 0) {
        ++ignored;
        continue;
      }
      const int p = pred.at<uint8_t>(y, x);
      ++total;
      ++actual[r];
      ++predicted[p];
      ++confusion[r][cols.of[p]];
      if (p == truth[r].label) {
        ++correct;
        ++tp[r];
      }
    }
  if (total == 0) throw cp::InputError(*args.get("labels") + ": no pixel has a value listed in --classes");
  auto ratio = [](int64_t a, int64_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  auto labelName = [&](size_t l) { return l ? b.set.at(static_cast<Label>(l)).name : std::string(kUnknownClass); };
  const double accuracy = ratio(correct, total);
  if (args.has("json")) {
    nlohmann::json j = {{"image", imagePath},
                        {"accuracy", accuracy},
                        {"scored_pixels", total},
                        {"ignored_pixels", ignored},
                        {"classes", nlohmann::json::array()},
                        {"confusion", {{"columns", cols.names}, {"rows", nlohmann::json::array()}}},
                        {"predicted", nlohmann::json::array()}};
    for (size_t r = 0; r < truth.size(); ++r) {
      const TruthClass& t = truth[r];
      j["classes"].push_back({{"name", t.name},
                              {"label", t.label},
                              {"mask_values", t.values},
                              {"precision", ratio(tp[r], predicted[t.label])},
                              {"recall", ratio(tp[r], actual[r])},
                              {"support", actual[r]}});
      j["confusion"]["rows"].push_back({{"truth", t.name}, {"counts", confusion[r]}});
    }
    for (size_t l = 0; l <= b.set.size(); ++l)
      j["predicted"].push_back({{"name", labelName(l)}, {"label", l}, {"pixels", predicted[l]}});
    std::cout << j.dump() << "\n";
    return cp::cli::kOk;
  }
  std::cout << std::fixed << std::setprecision(4);
  std::cout << "class            precision  recall   support\n";
  for (size_t r = 0; r < truth.size(); ++r)
    std::cout << std::left << std::setw(16) << truth[r].name << " " << std::setw(9)
              << ratio(tp[r], predicted[truth[r].label]) << "  " << std::setw(7) << ratio(tp[r], actual[r]) << "  "
              << actual[r] << "\n";
  std::cout << "accuracy " << accuracy << " over " << total << " pixels (" << ignored << " ignored)\n";

  std::cout << "\nconfusion (scored pixels; rows: truth, columns: predicted)\n" << std::setw(16) << "truth";
  for (const std::string& c : cols.names) std::cout << " " << std::right << std::setw(10) << c;
  std::cout << "\n";
  for (size_t r = 0; r < truth.size(); ++r) {
    std::cout << std::left << std::setw(16) << truth[r].name;
    for (int64_t n : confusion[r]) std::cout << " " << std::right << std::setw(10) << n;
    std::cout << "\n";
  }
  std::cout << std::left << "predicted pixels per label (scored pixels):";
  for (size_t l = 0; l <= b.set.size(); ++l) std::cout << " " << labelName(l) << " " << predicted[l];
  std::cout << "\n";
  if (predicted[0] == total) std::cout << "note: nothing was predicted: every scored pixel is unknown\n";
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("score", "segmentation precision/recall/accuracy against a label mask", run);
