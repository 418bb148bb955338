// `chromaplan score`: segmentation accuracy of a color map against a
// hand-labelled mask (per-class precision/recall, overall accuracy).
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
    "usage: chromaplan score MAP IMAGE --labels MASK.png --classes 1=white,2=green,... [--json]\n"
    "\n"
    "Segments IMAGE through MAP and compares with MASK (8-bit, same size).\n"
    "  --classes V=NAME,...  mask value V is ground truth for map color NAME; the\n"
    "                        names 'unknown'/'background' mean label 0 (pixels that\n"
    "                        should stay unlabelled)\n"
    "Mask value 0 and values not listed are ignored (not scored).\n"
    "precision(c) = correct c / predicted c, recall(c) = correct c / true c,\n"
    "accuracy = correct / scored pixels; a scored pixel predicted as a color not\n"
    "in --classes counts as wrong.\n"
    "  --json                print one JSON object instead of a table\n"
    "  --ycbcr CONV          override the map's YCbCr convention\n";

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
  const auto classes = parseClassList(*args.get("classes"), "--classes");

  // mask value -> truth label (0 = should be unknown); -1 = ignored.
  int truthOf[256];
  std::fill(std::begin(truthOf), std::end(truthOf), -1);
  std::vector<std::pair<std::string, int>> scored;  // (name, map label)
  for (const auto& [value, name] : classes) {
    int label;
    if (name == "unknown" || name == "background")
      label = 0;
    else if (!(label = b.set.find(name)))
      throw cp::InputError("--classes: '" + name + "' is not a color of " + args.positional()[0]);
    if (value == 0) throw cp::InputError("--classes: mask value 0 is reserved for ignored pixels");
    truthOf[value] = label;
    scored.emplace_back(name, label);
  }
  const YcbcrConvention conv = args.has("ycbcr") ? parseConvention(*args.get("ycbcr")) : b.set.convention;
  const cv::Mat pred = segment(b.map, toYcbcr(bgr, ChannelOrder::kBgr, conv));

  std::vector<int64_t> tp(256, 0), predicted(256, 0), actual(256, 0);
  int64_t total = 0, correct = 0, ignored = 0;
  for (int y = 0; y < pred.rows; ++y)
    for (int x = 0; x < pred.cols; ++x) {
      const int t = truthOf[mask.at<uint8_t>(y, x)];
      if (t < 0) {
        ++ignored;
        continue;
      }
      const int p = pred.at<uint8_t>(y, x);
      ++total;
      ++actual[t];
      ++predicted[p];
      if (p == t) {
        ++correct;
        ++tp[t];
      }
    }
  if (total == 0) throw cp::InputError(*args.get("labels") + ": no pixel has a value listed in --classes");
  auto ratio = [](int64_t a, int64_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  const double accuracy = ratio(correct, total);
  if (args.has("json")) {
    nlohmann::json j = {{"image", imagePath},
                        {"accuracy", accuracy},
                        {"scored_pixels", total},
                        {"ignored_pixels", ignored},
                        {"classes", nlohmann::json::array()}};
    for (const auto& [name, l] : scored)
      j["classes"].push_back({{"name", name},
                              {"label", l},
                              {"precision", ratio(tp[l], predicted[l])},
                              {"recall", ratio(tp[l], actual[l])},
                              {"support", actual[l]}});
    std::cout << j.dump() << "\n";
  } else {
    std::cout << std::fixed << std::setprecision(4);
    std::cout << "class            precision  recall   support\n";
    for (const auto& [name, l] : scored)
      std::cout << std::left << std::setw(16) << name << " " << std::setw(9) << ratio(tp[l], predicted[l]) << "  "
                << std::setw(7) << ratio(tp[l], actual[l]) << "  " << actual[l] << "\n";
    std::cout << "accuracy " << accuracy << " over " << total << " pixels (" << ignored << " ignored)\n";
  }
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("score", "segmentation precision/recall/accuracy against a label mask", run);
