#include "chromaplan/color/col_io.hpp"

#include <array>
#include <cctype>

#include "chromaplan/util/errors.hpp"

namespace cp::color {

const std::vector<std::string>& utColNames() {
  static const std::vector<std::string> names = {"green", "white", "orange", "pink", "blue", "yellow", "robot_white"};
  return names;
}

int utColNumber(const std::string& name) {
  std::string key;
  for (char ch : name)
    if (std::isalnum(static_cast<unsigned char>(ch)))
      key += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  static const std::array<std::pair<const char*, int>, 9> table = {{{"green", 1},
                                                                    {"fieldgreen", 1},
                                                                    {"white", 2},
                                                                    {"orange", 3},
                                                                    {"pink", 4},
                                                                    {"blue", 5},
                                                                    {"yellow", 6},
                                                                    {"robotwhite", 7},
                                                                    {"undefined", 0}}};
  for (const auto& [n, v] : table)
    if (key == n) return v;
  return -1;
}

std::vector<uint8_t> encodeCol(const MapBundle& b, ColUnmapped policy) {
  std::array<uint8_t, 256> lut{};  // our label -> UT number; 0 stays 0
  for (size_t k = 1; k <= b.set.size(); ++k) {
    const std::string& name = b.set.at(static_cast<Label>(k)).name;
    const int ut = utColNumber(name);
    if (ut < 0 && policy == ColUnmapped::kError)
      throw InputError("color '" + name +
                       "' has no UT Austin Villa .col number (known: green/field_green, white, orange, pink, blue, "
                       "yellow, robot_white); rename it or use --col-unmapped undefined");
    lut[k] = static_cast<uint8_t>(ut < 0 ? 0 : ut);
  }
  std::vector<uint8_t> out(ColorMap::kCells);
  const uint8_t* t = b.map.data();
  for (size_t i = 0; i < ColorMap::kCells; ++i) out[i] = lut[t[i]];
  return out;
}

MapBundle decodeCol(const std::vector<uint8_t>& bytes, const std::string& source,
                    const std::vector<std::string>& names) {
  if (bytes.size() != ColorMap::kCells)
    throw InputError(source + ": a .col table has exactly 2097152 bytes, this file has " +
                     std::to_string(bytes.size()));
  const std::vector<std::string>& use = names.empty() ? utColNames() : names;
  MapBundle b;
  for (const std::string& n : use) b.set.add(n, defaultDisplayColor(n));
  for (size_t i = 0; i < bytes.size(); ++i)
    if (bytes[i] > use.size())
      throw InputError(source + ": byte " + std::to_string(i) + " has label " + std::to_string(bytes[i]) +
                       " but only " + std::to_string(use.size()) + " color names are known (pass --names)");
  std::copy(bytes.begin(), bytes.end(), b.map.data());
  return b;
}

}  // namespace cp::color
