// The color-format registry: one table of every color-map file format with its
// name, the file name a learning run writes it under, its encoder, decoder and
// options. `chromaplan export`/`import`, the run outputs, the GUI's export
// panel and the tests all iterate this table, so a new format is one file
// (codec + its ColorFormat) plus one entry in color_formats.cpp.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "chromaplan/color/map_bundle.hpp"

namespace cp::color {

// Options as given on the command line: name (without "--") -> value ("" for a flag).
using FormatOptions = std::map<std::string, std::string>;

struct FormatOption {
  std::string name;     // command-line name without "--"
  std::string metavar;  // shown in --help; empty = a flag without value
  std::string help;
};

struct Encoded {
  std::vector<uint8_t> bytes;
  std::vector<std::string> notes;  // for the user: what was left out, agreement, ...
};

struct Decoded {
  MapBundle bundle;
  std::vector<std::string> warnings;  // the file loads, but another reader may read it differently
};

using EncodeFn = std::function<Encoded(const MapBundle&, const FormatOptions&)>;
// Throws InputError naming `source` and the record at fault.
using DecodeFn = std::function<Decoded(const std::vector<uint8_t>&, const std::string& source, const FormatOptions&)>;

struct ColorFormat {
  std::string name;     // --format value
  std::string runFile;  // file name in a learning run's output directory ("" = not a run output)
  std::string summary;  // one line for --help
  EncodeFn encode;      // empty: import only
  DecodeFn decode;      // empty: export only
  std::vector<FormatOption> exportOptions, importOptions;
  FormatOptions runOptions;  // the options a learning run exports with
};

const std::vector<ColorFormat>& colorFormats();
const ColorFormat* findColorFormat(const std::string& name);  // nullptr if unknown

// Option values for the format files. A bad value throws InputError naming --name.
double optionDouble(const FormatOptions& o, const std::string& name, double fallback);
long optionInt(const FormatOptions& o, const std::string& name, long fallback, long lo, long hi);
std::string optionChoice(const FormatOptions& o, const std::string& name, const std::vector<std::string>& choices);
bool optionFlag(const FormatOptions& o, const std::string& name);
// "a,b=2,c" -> {"a", "b=2", "c"}; an absent option gives {}.
std::vector<std::string> optionList(const FormatOptions& o, const std::string& name);

// A color is learnt if it has statistics or cells in the table. Never-learnt
// colors (a world's clutter the run never reached) are left out of exports.
bool isLearnt(const MapBundle& b, Label label);

// Key for matching color names to another tool's names: lower case, letters
// and digits only ("Field_Green", "field green" -> "fieldgreen").
std::string nameKey(const std::string& name);

// "# values: YCbCr BT.601 full range (Y, Cb, Cr 0..255)": the line text formats
// write so a reader knows which YCbCr range the thresholds assume.
std::string rangeComment(YcbcrConvention c);

}  // namespace cp::color
