// `chromaplan import`: reads another team's color table into a .cpmap.
#include <iostream>

#include "chromaplan/color/cmvision_io.hpp"
#include "chromaplan/color/col_io.hpp"
#include "chromaplan/color/cpmap_io.hpp"
#include "chromaplan/color/file_io.hpp"
#include "chromaplan/color/stats_json.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

using namespace cp::color;

const char* kHelp =
    "usage: chromaplan import FILE --format col|cmvision|cpmap|json --out MAP [options]\n"
    "\n"
    "  col       UT Austin Villa raw 128^3 table (exactly 2097152 bytes); table\n"
    "            value k is named by --names (default: green,white,orange,pink,\n"
    "            blue,yellow,robot_white for 1..7) and becomes our label k\n"
    "  cmvision  CMVision colors.txt; boxes are rasterised at cell resolution, the\n"
    "            first listed color wins overlaps\n"
    "  cpmap     chromaplan map (verified copy)\n"
    "  json      color statistics from `export --format json`; the map is rebuilt\n"
    "Imported col/cmvision maps carry no Gaussian statistics; their table is kept as is.\n"
    "  --names a,b,...   names for .col values 1..N\n"
    "  --force           overwrite MAP\n";

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv, {"format", "out", "names"}, {"force"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  if (args.positional().size() != 1) throw cp::cli::UsageError("expected exactly one FILE");
  const auto format = args.get("format");
  const auto out = args.get("out");
  if (!format || !out) throw cp::cli::UsageError("--format and --out are required");
  if (*format != "col" && *format != "cmvision" && *format != "cpmap" && *format != "json")
    throw cp::cli::UsageError("unknown --format '" + *format + "'");
  checkOutputPath(*out, args.has("force"));
  const std::string in = args.positional()[0];

  MapBundle b;
  if (*format == "col") {
    std::vector<std::string> names;
    if (auto n = args.get("names")) {
      size_t s = 0;
      while (s <= n->size()) {
        size_t e = n->find(',', s);
        if (e == std::string::npos) e = n->size();
        names.push_back(n->substr(s, e - s));
        s = e + 1;
      }
    }
    b = decodeCol(cp::readFileBytes(in), in, names);
  } else if (*format == "cmvision") {
    b = decodeCmvision(cp::readFileText(in), in);
  } else if (*format == "cpmap") {
    b = loadCpmap(in);
  } else {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(cp::readFileText(in));
    } catch (const nlohmann::json::exception& e) {
      throw cp::InputError(in + ": invalid JSON: " + e.what());
    }
    b = bundleFromSet(statsFromJson(j, in));
  }
  saveCpmap(*out, b);
  std::cout << "wrote " << *out << " (" << b.set.size() << " colors)\n";
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("import", "read a .col, CMVision colors.txt, JSON stats or .cpmap into a .cpmap", run);
