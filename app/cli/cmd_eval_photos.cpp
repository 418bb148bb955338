// `chromaplan eval-photos`: the real-photo benchmark. Learns from a labelled
// photo set's train frames, scores its test frames, and runs the peer
// classifiers in the same run (core/eval/photo_benchmark.hpp).
#include <iostream>
#include <nlohmann/json.hpp>

#include "chromaplan/color/file_io.hpp"
#include "chromaplan/eval/photo_benchmark.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

const char* kHelp =
    "usage: chromaplan eval-photos DIR [options]\n"
    "\n"
    "DIR holds images/ and masks/ (8-bit label masks of the same names) and the\n"
    "lists train.txt and test.txt, as assets/samples/hulks-spl does. Every method\n"
    "learns from the train frames' labelled pixels, builds a 128^3 color map, and\n"
    "labels the test frames through it. Accuracy is pixel-weighted over the listed\n"
    "classes; 'others' pixels should stay unlabelled.\n"
    "  --classes LIST   mask value -> color (default 1=green,2=white,4=white);\n"
    "                   several values may share a color\n"
    "  --others V       mask value that should stay unlabelled (default 6; -1 none)\n"
    "  --train-frames N learn from the first N frames of train.txt only\n"
    "  --all-variants   also every forced --model kind and the map without bound\n"
    "  --report F.md    also write the table as Markdown\n"
    "  --json F.json    also write per-frame figures as JSON\n"
    "  --force          overwrite existing output files\n";

nlohmann::json toJson(const cp::PhotoBenchmarkResult& r) {
  nlohmann::json j = {{"dataset", r.dataset}, {"train_pixels", r.trainPixels}, {"colors", r.colors}};
  for (const auto& m : r.methods) {
    nlohmann::json jm = {{"method", m.method},
                         {"description", m.description},
                         {"accuracy", m.accuracy()},
                         {"mean_recall", m.meanRecall()},
                         {"others_unlabelled", m.othersUnlabelled(false)},
                         {"others_unlabelled_no_field", m.othersUnlabelled(true)},
                         {"class_pixels", m.classPixels},
                         {"class_correct", m.classCorrect},
                         {"fit_ms", m.buildMs}};
    for (const auto& f : m.frames)
      jm["frames"].push_back({{"frame", f.frame},
                              {"scored", f.scored},
                              {"correct", f.correct},
                              {"others", f.others},
                              {"others_unlabelled", f.othersUnlabelled},
                              {"has_field", f.hasField}});
    j["methods"].push_back(jm);
  }
  return j;
}

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv, {"classes", "others", "report", "json", "train-frames"}, {"force", "all-variants"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  if (args.positional().size() != 1) throw cp::cli::UsageError("expected exactly one DIR");
  const bool force = args.has("force");
  const auto report = args.get("report"), json = args.get("json");
  if (report) cp::color::checkOutputPath(*report, force);
  if (json) cp::color::checkOutputPath(*json, force);

  cp::PhotoBenchmarkOptions opt;
  if (const auto classes = args.get("classes")) {
    opt.classes = cp::color::parseClassList(*classes, "--classes");
    for (const auto& [value, name] : opt.classes)
      if (name == cp::color::kUnknownClass)
        throw cp::cli::UsageError("--classes: pixels that should stay unlabelled are given by --others, not '" +
                                  std::to_string(value) + "=" + name + "'");
  }
  opt.trainFrames = static_cast<size_t>(args.getInt("train-frames", 0));
  opt.allVariants = args.has("all-variants");
  opt.othersValue = static_cast<int>(args.getInt("others", opt.othersValue));
  if (opt.othersValue < -1 || opt.othersValue > 255) throw cp::cli::UsageError("--others must be in -1..255");
  if (opt.othersValue > 0 && opt.classes.count(opt.othersValue))
    throw cp::cli::UsageError("--others " + std::to_string(opt.othersValue) + " is also listed in --classes");

  const auto result = cp::runPhotoBenchmark(cp::loadPhotoDataset(args.positional()[0]), opt);
  const std::string table = cp::photoBenchmarkMarkdown(result);
  std::cout << "dataset: " << result.dataset << " (" << result.trainPixels << " labelled train pixels)\n" << table;
  if (report)
    cp::writeFileAtomic(*report, "# Real-photo benchmark\n\nDataset: `" + result.dataset + "`, " +
                                     std::to_string(result.trainPixels) + " labelled train pixels.\n\n" + table);
  if (json) cp::writeFileAtomic(*json, toJson(result).dump(2) + "\n");
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("eval-photos", "real-photo benchmark: learn from labelled photos, score, compare with peers", run);
