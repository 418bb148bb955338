// `chromaplan masks`: lists the values in label masks (pixel count and share per
// value, per mask and over all of them) and suggests a --classes line, so a
// user can see what a dataset's masks hold before learning from them.
#include <array>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "chromaplan/color/file_io.hpp"
#include "cli/command.hpp"
#include "common/args.hpp"

namespace {

using namespace cp::color;

const char* kHelp =
    "usage: chromaplan masks MASK... [--json]\n"
    "\n"
    "Reads each label mask as learn-regions and score do (8-bit grey, or RGB/RGBA\n"
    "with equal channels) and prints every value present with its pixel count and\n"
    "share, then the totals over all masks and a suggested --classes line.\n"
    "The suggestion lists every value but 0 with a name COLOR<value> to replace:\n"
    "  - 0 means 'not labelled' and is never learnt or scored;\n"
    "  - several values may name one color (e.g. lines and goal posts both white);\n"
    "  - a value named 'unknown' marks pixels that should stay unlabelled (score\n"
    "    checks they are; learn-regions uses them as negative samples);\n"
    "  - a value left out of --classes is ignored.\n"
    "  --json   print one JSON object instead of the tables\n";

using Histogram = std::array<int64_t, 256>;

struct MaskCounts {
  std::string path;
  int width = 0, height = 0;
  Histogram counts{};
};

MaskCounts countValues(const std::string& path) {
  // readLabelMask checks the size against an image's; here the mask is its own
  // image, so its size comes from decoding it once as a photo first.
  const cv::Mat mask = readLabelMask(path, readImageBgr(path).size());
  MaskCounts m;
  m.path = path;
  m.width = mask.cols;
  m.height = mask.rows;
  for (int y = 0; y < mask.rows; ++y) {
    const uint8_t* row = mask.ptr<uint8_t>(y);
    for (int x = 0; x < mask.cols; ++x) ++m.counts[row[x]];
  }
  return m;
}

int64_t sum(const Histogram& h) {
  int64_t n = 0;
  for (int64_t c : h) n += c;
  return n;
}

double share(int64_t n, int64_t total) {
  return total ? static_cast<double>(n) / static_cast<double>(total) : 0.0;
}

nlohmann::json valuesJson(const Histogram& h) {
  const int64_t total = sum(h);
  nlohmann::json values = nlohmann::json::array();
  for (int v = 0; v < 256; ++v)
    if (h[v]) values.push_back({{"value", v}, {"pixels", h[v]}, {"share", share(h[v], total)}});
  return values;
}

void printValues(const Histogram& h) {
  const int64_t total = sum(h);
  std::cout << "  value      pixels    share\n";
  for (int v = 0; v < 256; ++v)
    if (h[v])
      std::cout << "  " << std::right << std::setw(5) << v << "  " << std::setw(10) << h[v] << "  " << std::setw(6)
                << std::fixed << std::setprecision(2) << 100.0 * share(h[v], total) << "%"
                << (v == 0 ? "  (not labelled)" : "") << "\n";
}

// "1=COLOR1,2=COLOR2,...": every labelled value present, in value order.
std::string suggestedClasses(const Histogram& h) {
  std::ostringstream s;
  for (int v = 1; v < 256; ++v)
    if (h[v]) s << (s.tellp() > 0 ? "," : "") << v << "=COLOR" << v;
  return s.str();
}

int run(const std::vector<std::string>& argv) {
  cp::cli::Args args(argv, {}, {"json"});
  if (args.wantsHelp()) {
    std::cout << kHelp;
    return cp::cli::kOk;
  }
  if (args.positional().empty()) throw cp::cli::UsageError("expected at least one MASK");
  std::vector<MaskCounts> masks;
  Histogram total{};
  for (const std::string& path : args.positional()) {
    masks.push_back(countValues(path));
    for (int v = 0; v < 256; ++v) total[v] += masks.back().counts[v];
  }
  const std::string classes = suggestedClasses(total);

  if (args.has("json")) {
    nlohmann::json j = {{"masks", nlohmann::json::array()},
                        {"total", {{"masks", masks.size()}, {"pixels", sum(total)}, {"values", valuesJson(total)}}},
                        {"suggested_classes", classes}};
    for (const MaskCounts& m : masks)
      j["masks"].push_back({{"path", m.path},
                            {"width", m.width},
                            {"height", m.height},
                            {"pixels", sum(m.counts)},
                            {"values", valuesJson(m.counts)}});
    std::cout << j.dump() << "\n";
    return cp::cli::kOk;
  }
  for (const MaskCounts& m : masks) {
    std::cout << m.path << " (" << m.width << "x" << m.height << ")\n";
    printValues(m.counts);
  }
  std::cout << "total over " << masks.size() << " mask" << (masks.size() == 1 ? "" : "s") << " (" << sum(total)
            << " pixels)\n";
  printValues(total);
  if (classes.empty()) {
    std::cout << "no labelled pixels: every value is 0 ('not labelled')\n";
    return cp::cli::kOk;
  }
  std::cout << "suggested: --classes " << classes << "\n"
            << "  replace each COLOR<value> by a color name; several values may name one color,\n"
            << "  'unknown' marks pixels that should stay unlabelled, and a value left out is\n"
            << "  ignored; 0 means 'not labelled' and is never listed\n";
  return cp::cli::kOk;
}

}  // namespace

CHROMAPLAN_COMMAND("masks", "list the values of label masks and suggest a --classes line", run);
