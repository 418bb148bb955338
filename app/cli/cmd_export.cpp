// `chromaplan export`: writes a .cpmap color map in another format. Formats,
// their options and help come from the color-format registry.
#include <iostream>
#include <set>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/file_io.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "cli/command.hpp"
#include "cli/format_help.hpp"
#include "common/args.hpp"

namespace {

using namespace cp::color;

int run(const std::vector<std::string>& argv) {
  std::set<std::string> values = {"format", "out"}, flags = {"force"};
  cp::cli::collectFormatOptions(cp::cli::FormatSide::kExport, values, flags);
  cp::cli::Args args(argv, values, flags);
  if (args.wantsHelp()) {
    std::cout << cp::cli::formatHelp("usage: chromaplan export MAP --format FORMAT --out FILE [options]",
                                     cp::cli::FormatSide::kExport)
              << "  --force                     overwrite FILE (a regular file only)\n";
    return cp::cli::kOk;
  }
  if (args.positional().size() != 1) throw cp::cli::UsageError("expected exactly one MAP");
  const auto formatName = args.get("format");
  const auto out = args.get("out");
  if (!formatName || !out) throw cp::cli::UsageError("--format and --out are required");
  const ColorFormat* format = findColorFormat(*formatName);
  if (!format || !format->encode) throw cp::cli::UsageError("unknown export --format '" + *formatName + "'");
  const FormatOptions options = cp::cli::formatOptions(args, *format, cp::cli::FormatSide::kExport);
  checkOutputPath(*out, args.has("force"));

  const MapBundle b = loadCpmap(args.positional()[0]);
  const Encoded e = format->encode(b, options);
  cp::writeFileAtomic(*out, e.bytes.data(), e.bytes.size());
  std::cout << "wrote " << *out << " from " << args.positional()[0] << " (" << mapSummary(b) << ")\n";
  for (const std::string& n : e.notes) std::cout << "note: " << n << "\n";
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("export", "write a color map as .col, CMVision, SSL-Vision LUT, PNG atlas, JSON or .cpmap", run);
