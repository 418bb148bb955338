// `chromaplan segment`: runs a photo through a color map and writes a
// color-coded overlay (and optionally the raw label image).
#include <filesystem>
#include <iostream>

#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/util/errors.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

using namespace cp::color;

const char* kHelp =
    "usage: chromaplan segment MAP IMAGE --out SEG.png [options]\n"
    "\n"
    "Converts IMAGE (BGR, any format OpenCV reads) to YCbCr with the map's\n"
    "convention, labels every pixel through MAP (.cpmap) and writes SEG.png with\n"
    "each label in its display color and unknown (0) black.\n"
    "  --blend A          alpha-blend colors over the photo (0 < A <= 1); unknown\n"
    "                     pixels then show the photo darkened under a dark grey\n"
    "                     diagonal hatch, so unlabelled field never looks green\n"
    "  --labels-out FILE  also write the raw label image (pixel value = label)\n"
    "  --ycbcr CONV       override the map's convention (bt601-full|bt601-limited)\n"
    "  --force            overwrite existing output files\n";

// A directory opens as a stream and fails only when read, with a library
// message (exit 1); name it as bad input instead.
void requireRegularFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw cp::InputError(path + ": is a directory, not a file");
}

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv, {"out", "blend", "labels-out", "ycbcr"}, {"force"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  const auto& pos = args.requirePositional({"MAP", "IMAGE"});
  for (const auto& in : pos) requireRegularFile(in);
  const auto out = args.get("out");
  if (!out) throw cp::cli::UsageError("--out SEG.png is required");
  const bool force = args.has("force");
  checkOutputPath(*out, force);
  const auto labelsOut = args.get("labels-out");
  if (labelsOut) checkOutputPath(*labelsOut, force);
  const double alpha = args.getDouble("blend", 0);
  if (args.has("blend") && !(alpha > 0 && alpha <= 1)) throw cp::cli::UsageError("--blend must be in (0, 1]");

  const MapBundle b = loadCpmap(pos[0]);
  const cv::Mat bgr = readImageBgr(pos[1]);
  const YcbcrConvention conv = args.has("ycbcr") ? parseConvention(*args.get("ycbcr")) : b.set.convention;
  const cv::Mat labels = segment(b.map, toYcbcr(bgr, ChannelOrder::kBgr, conv));
  writeImageFile(*out, renderLabels(b.set, labels, args.has("blend") ? bgr : cv::Mat(), alpha, UnknownStyle::kHatch));
  if (labelsOut) writeImageFile(*labelsOut, labels);

  std::vector<int64_t> counts(b.set.size() + 1, 0);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) ++counts[labels.at<uint8_t>(y, x)];
  const double total = static_cast<double>(labels.total());
  std::cout << "unknown: " << 100.0 * counts[0] / total << "%" << (args.has("blend") ? " (hatched)" : " (black)")
            << "\n";
  for (size_t k = 1; k <= b.set.size(); ++k)
    std::cout << b.set.at(static_cast<Label>(k)).name << ": " << 100.0 * counts[k] / total << "%\n";
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("segment", "label a photo through a color map and write an overlay", run);
