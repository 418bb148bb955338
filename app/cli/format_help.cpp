#include "cli/format_help.hpp"

#include <sstream>

namespace cp::cli {

namespace {
const std::vector<color::FormatOption>& optionsOf(const color::ColorFormat& f, FormatSide side) {
  return side == FormatSide::kExport ? f.exportOptions : f.importOptions;
}
bool hasSide(const color::ColorFormat& f, FormatSide side) {
  return side == FormatSide::kExport ? static_cast<bool>(f.encode) : static_cast<bool>(f.decode);
}
// Greedy word wrap at `width` columns, continuation lines indented by `indent`.
std::string wrap(const std::string& text, size_t indent, size_t width) {
  std::istringstream in(text);
  std::string word, out, line;
  while (in >> word) {
    if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line + "\n";
}
std::string padded(const std::string& s, size_t w) {
  return s.size() + 1 >= w ? s + "\n" + std::string(w + 2, ' ') : s + std::string(w - s.size(), ' ');
}
}  // namespace

void collectFormatOptions(FormatSide side, std::set<std::string>& values, std::set<std::string>& flags) {
  for (const color::ColorFormat& f : color::colorFormats())
    for (const color::FormatOption& o : optionsOf(f, side)) (o.metavar.empty() ? flags : values).insert(o.name);
}

std::string formatHelp(const std::string& usage, FormatSide side) {
  constexpr size_t kCol = 30, kWidth = 100;
  std::string h = usage + "\n\nFORMAT:\n";
  for (const color::ColorFormat& f : color::colorFormats())
    if (hasSide(f, side)) h += "  " + padded(f.name, kCol - 2) + wrap(f.summary, kCol, kWidth);
  h += "Options:\n";
  for (const color::ColorFormat& f : color::colorFormats())
    if (hasSide(f, side))
      for (const color::FormatOption& o : optionsOf(f, side))
        h += "  " + padded("--" + o.name + (o.metavar.empty() ? "" : " " + o.metavar), kCol - 2) +
             wrap("(" + f.name + ") " + o.help, kCol, kWidth);
  return h;
}

color::FormatOptions formatOptions(const Args& args, const color::ColorFormat& format, FormatSide side) {
  color::FormatOptions out;
  for (const color::ColorFormat& f : color::colorFormats())
    for (const color::FormatOption& o : optionsOf(f, side)) {
      if (!args.has(o.name)) continue;
      if (&f != &format) {
        bool alsoOurs = false;
        for (const color::FormatOption& mine : optionsOf(format, side)) alsoOurs = alsoOurs || mine.name == o.name;
        if (!alsoOurs) throw UsageError("--" + o.name + " applies to --format " + f.name + ", not " + format.name);
        continue;
      }
      out[o.name] = o.metavar.empty() ? "" : args.getOr(o.name, "");
    }
  return out;
}

}  // namespace cp::cli
