// `chromaplan export`: writes a .cpmap color map in another format.
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "chromaplan/color/atlas.hpp"
#include "chromaplan/color/cmvision_io.hpp"
#include "chromaplan/color/col_io.hpp"
#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/stats_json.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

using namespace cp::color;

const char* kHelp =
    "usage: chromaplan export MAP --format col|cmvision|png|json|cpmap --out FILE [options]\n"
    "\n"
    "  col       UT Austin Villa raw 128^3 table; colors mapped by name to their\n"
    "            numbers (green 1, white 2, orange 3, pink 4, blue 5, yellow 6,\n"
    "            robot_white 7)\n"
    "  cmvision  CMVision colors.txt, each color a YUV box of mean +- K sigma\n"
    "  png       atlas of Cb x Cr slices at 16 Y values\n"
    "  json      color statistics (names, display colors, count, mean, variance)\n"
    "  cpmap     chromaplan map (a verified copy)\n"
    "Options:\n"
    "  --sigma K                   box half-width for cmvision (default 2)\n"
    "  --col-unmapped error|undefined  colors without a UT number: fail (default)\n"
    "                              or write them as 0 UNDEFINED\n"
    "  --scale N                   atlas pixels per cell (default 2)\n"
    "  --force                     overwrite FILE\n";

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv, {"format", "out", "sigma", "col-unmapped", "scale"}, {"force"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  if (args.positional().size() != 1) throw cp::cli::UsageError("expected exactly one MAP");
  const auto format = args.get("format");
  const auto out = args.get("out");
  if (!format || !out) throw cp::cli::UsageError("--format and --out are required");
  if (*format != "col" && *format != "cmvision" && *format != "png" && *format != "json" && *format != "cpmap")
    throw cp::cli::UsageError("unknown --format '" + *format + "'");
  const double k = args.getDouble("sigma", 2.0);
  if (!(k > 0)) throw cp::cli::UsageError("--sigma must be > 0");
  const std::string unmapped = args.getOr("col-unmapped", "error");
  if (unmapped != "error" && unmapped != "undefined")
    throw cp::cli::UsageError("--col-unmapped must be error or undefined");
  const long scale = args.getInt("scale", 2);
  if (scale < 1 || scale > 8) throw cp::cli::UsageError("--scale must be 1..8");
  checkOutputPath(*out, args.has("force"));

  const MapBundle b = loadCpmap(args.positional()[0]);
  if (*format == "col") {
    const auto bytes = encodeCol(b, unmapped == "error" ? ColUnmapped::kError : ColUnmapped::kUndefined);
    cp::writeFileAtomic(*out, bytes.data(), bytes.size());
  } else if (*format == "cmvision") {
    cp::writeFileAtomic(*out, encodeCmvision(b, k));
  } else if (*format == "png") {
    const cv::Mat img = renderAtlas(b, static_cast<int>(scale));
    std::vector<uint8_t> buf;
    cv::imencode(".png", img, buf);
    cp::writeFileAtomic(*out, buf.data(), buf.size());
  } else if (*format == "json") {
    cp::writeFileAtomic(*out, statsToJson(b.set).dump(2) + "\n");
  } else {
    saveCpmap(*out, b);
  }
  std::cout << "wrote " << *out << "\n";
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("export", "write a color map as .col, CMVision colors.txt, PNG atlas, JSON or .cpmap", run);
