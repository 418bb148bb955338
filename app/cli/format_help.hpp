// What `export` and `import` share: their formats, options and help come from
// the color-format registry, so a new format needs no change here.
#pragma once

#include <set>
#include <string>

#include "chromaplan/color/color_formats.hpp"
#include "common/args.hpp"

namespace cp::cli {

enum class FormatSide { kExport, kImport };

// Adds every format's options of that side (value options and flags) to the parser's sets.
void collectFormatOptions(FormatSide side, std::set<std::string>& values, std::set<std::string>& flags);

// Usage line, one paragraph per format that can be exported (imported), then every option.
std::string formatHelp(const std::string& usage, FormatSide side);

// The format options given; one that belongs to another format is a UsageError.
color::FormatOptions formatOptions(const Args& args, const color::ColorFormat& format, FormatSide side);

}  // namespace cp::cli
