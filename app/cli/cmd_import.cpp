// `chromaplan import`: reads another team's color table into a .cpmap. Formats,
// their options and help come from the color-format registry.
#include <iostream>
#include <set>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/file_io.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "cli/command.hpp"
#include "cli/format_help.hpp"
#include "common/args.hpp"

namespace {

using namespace cp::color;

int run(const std::vector<std::string>& argv) {
  std::set<std::string> values = {"format", "out"}, flags = {"force"};
  cp::cli::collectFormatOptions(cp::cli::FormatSide::kImport, values, flags);
  cp::cli::Args args(argv, values, flags);
  if (args.wantsHelp()) {
    std::cout << cp::cli::formatHelp("usage: chromaplan import FILE --format FORMAT --out MAP [options]",
                                     cp::cli::FormatSide::kImport)
              << "Imported col/cmvision/ssl-lut maps carry no Gaussian statistics; their table is kept as is.\n"
              << "  --force                     overwrite MAP (a regular file only)\n";
    return cp::cli::kOk;
  }
  if (args.positional().size() != 1) throw cp::cli::UsageError("expected exactly one FILE");
  const auto formatName = args.get("format");
  const auto out = args.get("out");
  if (!formatName || !out) throw cp::cli::UsageError("--format and --out are required");
  const ColorFormat* format = findColorFormat(*formatName);
  if (!format || !format->decode) throw cp::cli::UsageError("unknown import --format '" + *formatName + "'");
  const FormatOptions options = cp::cli::formatOptions(args, *format, cp::cli::FormatSide::kImport);
  checkOutputPath(*out, args.has("force"));
  const std::string in = args.positional()[0];

  const Decoded d = format->decode(cp::readFileBytes(in), in, options);
  for (const std::string& w : d.warnings) std::cerr << "warning: " << w << "\n";
  saveCpmap(*out, d.bundle);
  std::cout << "wrote " << *out << " (" << mapSummary(d.bundle) << ")\n";
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("import", "read a .col, CMVision, SSL-Vision LUT, JSON stats or .cpmap into a .cpmap", run);
