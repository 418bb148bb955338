#include "chromaplan/color/col_io.hpp"

#include <array>
#include <set>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/color/table_pass.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp::color {

const std::vector<std::string>& utColNames() {
  static const std::vector<std::string> names = {"green", "white", "orange", "pink", "blue", "yellow", "robot_white"};
  return names;
}

int utColNumber(const std::string& name) {
  static const std::array<std::pair<const char*, int>, 9> table = {{{"green", 1},
                                                                    {"fieldgreen", 1},
                                                                    {"white", 2},
                                                                    {"orange", 3},
                                                                    {"pink", 4},
                                                                    {"blue", 5},
                                                                    {"yellow", 6},
                                                                    {"robotwhite", 7},
                                                                    {"undefined", 0}}};
  const std::string key = nameKey(name);
  for (const auto& [n, v] : table)
    if (key == n) return v;
  return -1;
}

std::vector<uint8_t> encodeCol(const MapBundle& b, ColUnmapped policy, std::vector<std::string>* notes) {
  std::vector<uint8_t> out;
  encodeCol(b, policy, notes, out);
  return out;
}

void encodeCol(const MapBundle& b, ColUnmapped policy, std::vector<std::string>* notes, std::vector<uint8_t>& out) {
  const std::vector<size_t> cells = labelCellCounts(b.map);
  LabelLut lut{};     // our label -> UT number; 0 stays 0
  std::string names;  // the --names that import needs to give back our labels
  int freeValue = 8;  // first value above the UT numbers
  for (size_t k = 1; k <= b.set.size(); ++k) {
    const std::string& name = b.set.at(static_cast<Label>(k)).name;
    const int ut = utColNumber(name);
    // A color the table cannot hold gets an unused value, so import still recreates it at label k.
    names += (names.empty() ? "" : ",") + name + (ut > 0 ? "" : "=" + std::to_string(freeValue++));
    if (ut >= 0 || cells[k] == 0) {  // a color without cells writes nothing: its name does not matter
      lut[k] = static_cast<uint8_t>(ut < 0 ? 0 : ut);
      continue;
    }
    if (policy == ColUnmapped::kError)
      throw InputError("color '" + name +
                       "' has no UT Austin Villa .col number (known: green/field_green, white, orange, pink, blue, "
                       "yellow, robot_white); rename it or use --col-unmapped undefined");
    if (notes) notes->push_back("'" + name + "' has no UT Austin Villa number and is written as UNDEFINED (0)");
  }
  if (notes && !names.empty()) notes->push_back("import with --names " + names + " to keep these labels");
  out.resize(ColorMap::kCells);
  translateLabels(b.map.data(), out.data(), ColorMap::kCells, lut, LabelLut{});
}

namespace {
// "name" (its UT number by name) or "name=K" -> (name, K).
std::pair<std::string, int> parseNameSpec(const std::string& spec, const std::string& source) {
  const size_t eq = spec.rfind('=');
  std::string name = spec.substr(0, eq);
  int value = -1;
  if (eq == std::string::npos) {
    value = utColNumber(name);
    if (value < 1)
      throw InputError(source + ": --names: '" + name + "' has no UT Austin Villa number; write " + name + "=K");
  } else {
    const std::string v = spec.substr(eq + 1);
    if (v.empty() || v.size() > 3 || v.find_first_not_of("0123456789") != std::string::npos || std::stoi(v) < 1 ||
        std::stoi(v) > 255)
      throw InputError(source + ": --names: '" + spec + "': the value must be 1..255");
    value = std::stoi(v);
  }
  return {name, value};
}
}  // namespace

MapBundle decodeCol(const std::vector<uint8_t>& bytes, const std::string& source,
                    const std::vector<std::string>& names) {
  MapBundle b;
  decodeCol(bytes, source, names, b);
  return b;
}

void decodeCol(const std::vector<uint8_t>& bytes, const std::string& source, const std::vector<std::string>& names,
               MapBundle& b) {
  if (bytes.size() != ColorMap::kCells)
    throw InputError(source + ": a .col table has exactly 2097152 bytes, this file has " +
                     std::to_string(bytes.size()));
  LabelLut lut{};  // table value -> our label; 0 = not named
  b.set = ColorModelSet{};
  std::set<int> seen;
  for (const std::string& spec : names.empty() ? utColNames() : names) {
    const auto [name, value] = parseNameSpec(spec, source);
    if (!seen.insert(value).second)
      throw InputError(source + ": --names: table value " + std::to_string(value) + " named twice");
    try {
      lut[value] = b.set.add(name, defaultDisplayColor(name));
    } catch (const InputError& e) {
      throw InputError(source + ": --names: " + e.what());
    }
  }
  LabelLut unnamed{};
  for (size_t v = 1; v < lut.size(); ++v) unnamed[v] = lut[v] == 0;
  if (translateLabels(bytes.data(), b.map.data(), bytes.size(), lut, unnamed)) {
    const size_t i = firstFlagged(bytes.data(), bytes.size(), unnamed);
    throw InputError(source + ": byte " + std::to_string(i) + " has label " + std::to_string(bytes[i]) +
                     " but no color is named for it (pass --names)");
  }
}

ColorFormat colFormat() {
  ColorFormat f;
  f.name = "col";
  f.runFile = "colormap.col";
  f.summary =
      "UT Austin Villa raw 128^3 table; colors mapped by name to their numbers (green 1, white 2, orange 3, "
      "pink 4, blue 5, yellow 6, robot_white 7)";
  f.exportOptions = {{"col-unmapped", "error|undefined",
                      "learnt colors without a UT number: fail (default) or write them as 0 UNDEFINED"}};
  f.importOptions = {{"names", "A,B=K,...",
                      "our colors in label order, each found in the table by its UT number or by =K (default: "
                      "green,white,orange,pink,blue,yellow,robot_white)"}};
  f.runOptions = {{"col-unmapped", "undefined"}};
  f.encode = [](const MapBundle& b, const FormatOptions& o) {
    const bool undefined = optionChoice(o, "col-unmapped", {"error", "undefined"}) == "undefined";
    Encoded e;
    e.bytes = encodeCol(b, undefined ? ColUnmapped::kUndefined : ColUnmapped::kError, &e.notes);
    return e;
  };
  f.decode = [](const std::vector<uint8_t>& bytes, const std::string& source, const FormatOptions& o) {
    return Decoded{decodeCol(bytes, source, optionList(o, "names")), {}};
  };
  return f;
}

}  // namespace cp::color
