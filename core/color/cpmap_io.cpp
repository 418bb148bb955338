#include "chromaplan/color/cpmap_io.hpp"

#include <cmath>
#include <cstring>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/byte_io.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp::color {

namespace {

constexpr uint8_t kMagic[8] = {'C', 'P', 'M', 'A', 'P', 0x1A, '\n', 0};
constexpr size_t kFixedHeader = 40;
constexpr size_t kMaxName = 64;

constexpr uint8_t kKnownFlags = 1 | 2;  // bit 0 enabled, bit 1 valid

std::string hex2(uint8_t v) {
  const char* d = "0123456789abcdef";
  return {d[v >> 4], d[v & 15]};
}

void decodeFields(const std::vector<uint8_t>& in, size_t body, const std::string& source, MapBundle& b);
void decodeCorrections(const std::vector<uint8_t>& in, LeReader& r, size_t tableOffset, const std::string& source,
                       MapBundle& b);

}  // namespace

std::vector<uint8_t> encodeCpmap(const MapBundle& b) {
  std::vector<uint8_t> out;
  encodeCpmap(b, out);
  return out;
}

void encodeCpmap(const MapBundle& b, std::vector<uint8_t>& out) {
  LeWriter w;  // header and color records; the table is appended to `out` directly
  w.bytes(kMagic, 8);
  w.u16(kCpmapVersion);
  w.u8(static_cast<uint8_t>(b.set.convention));
  w.u8(7);  // bits per channel
  w.u8(static_cast<uint8_t>(b.set.size()));
  w.u8(0);
  w.u8(0);
  w.u8(0);
  w.f64(b.set.params.unknownBound);
  w.f64(b.set.params.varianceFloor);
  const size_t offsetPos = w.size();
  w.u32(0);  // table offset, patched below
  w.u32(static_cast<uint32_t>(ColorMap::kCells));
  w.f64(b.set.params.lumaVarianceFloor);  // version 2
  w.f64(b.set.params.intensitySpread);    // version 4
  for (const ColorModel& c : b.set.colors()) {
    if (c.name.size() > kMaxName) throw InputError("color name '" + c.name + "' longer than 64 bytes");
    w.u8(static_cast<uint8_t>(c.name.size()));
    w.bytes(c.name.data(), c.name.size());
    w.u8(c.display.r);
    w.u8(c.display.g);
    w.u8(c.display.b);
    w.u8(static_cast<uint8_t>((c.enabled ? 1 : 0) | (c.valid ? 2 : 0)));
    w.u64(c.stats.count());
    for (int ch = 0; ch < 3; ++ch) w.f64(c.stats.mean(ch));
    for (int ch = 0; ch < 3; ++ch) w.f64(c.stats.variance(ch));
  }
  // Version 3 and later: the corrections sit between the color records and the
  // table, so the table offset and the size check of versions 1 and 2 are unchanged.
  w.u32(static_cast<uint32_t>(b.corrections.size()));
  for (const MapCorrection& c : b.corrections) {
    w.u8(c.label);
    w.u8(0);
    w.u8(0);
    w.u8(0);
    w.u32(static_cast<uint32_t>(c.cells.size()));
    for (uint32_t cell : c.cells) w.u32(cell);
  }
  w.patchU32(offsetPos, static_cast<uint32_t>(w.size()));
  out.assign(w.data(), w.data() + w.size());
  out.insert(out.end(), b.map.data(), b.map.data() + ColorMap::kCells);
  appendU32(out, crc32(out.data(), out.size()));
}

MapBundle decodeCpmap(const std::vector<uint8_t>& in, const std::string& source) {
  MapBundle b;
  decodeCpmap(in, source, b);
  return b;
}

void decodeCpmap(const std::vector<uint8_t>& in, const std::string& source, MapBundle& out) {
  if (in.size() < kFixedHeader + 4)
    throw InputError(source + ": file too small for a .cpmap (" + std::to_string(in.size()) + " bytes)");
  if (std::memcmp(in.data(), kMagic, 8) != 0) throw InputError(source + ": bad magic, not a .cpmap file");
  // Size check first so truncation is reported as such rather than as a checksum error.
  {
    const uint64_t expected = uint64_t{loadU32(in.data() + 32)} + loadU32(in.data() + 36) + 4;
    if (expected != in.size())
      throw InputError(source + ": file has " + std::to_string(in.size()) + " bytes but its header implies " +
                       std::to_string(expected) + " (truncated or not a .cpmap)");
  }
  const size_t body = in.size() - 4;
  if (crc32(in.data(), body) != loadU32(in.data() + body))
    throw InputError(source + ": checksum mismatch (file is corrupt or truncated)");

  try {
    decodeFields(in, body, source, out);
  } catch (const std::length_error& e) {
    throw InputError(source + ": truncated header: " + e.what());
  }
}

namespace {

void decodeFields(const std::vector<uint8_t>& in, size_t body, const std::string& source, MapBundle& b) {
  LeReader r(in.data(), body, 8);
  const uint16_t version = r.u16("version");
  if (version < 1 || version > kCpmapVersion)
    throw InputError(source + ": unsupported version " + std::to_string(version) + " (this build reads 1 to 4)");
  b.set = ColorModelSet{};
  const uint8_t space = r.u8("color space");
  if (space > 1) throw InputError(source + ": unknown color space " + std::to_string(space));
  b.set.convention = static_cast<YcbcrConvention>(space);
  const uint8_t bits = r.u8("bits per channel");
  if (bits != 7) throw InputError(source + ": bits per channel is " + std::to_string(bits) + ", only 7 supported");
  const uint8_t n = r.u8("color count");
  if (n > kMaxColors) throw InputError(source + ": color count " + std::to_string(n) + " exceeds 31");
  const uint8_t* reserved = r.take(3, "reserved bytes");
  if (reserved[0] || reserved[1] || reserved[2]) throw InputError(source + ": reserved bytes 13..15 must be 0");
  b.set.params.unknownBound = r.f64("unknown bound");
  if (std::isnan(b.set.params.unknownBound)) throw InputError(source + ": unknown bound is NaN");
  b.set.params.varianceFloor = r.f64("variance floor");
  if (!(b.set.params.varianceFloor > 0) || !std::isfinite(b.set.params.varianceFloor))
    throw InputError(source + ": variance floor must be positive");
  const uint32_t tableOffset = r.u32("table offset");
  const uint32_t tableSize = r.u32("table size");
  if (version >= 2) {
    b.set.params.lumaVarianceFloor = r.f64("luma variance floor");
    if (!(b.set.params.lumaVarianceFloor >= 0) || !std::isfinite(b.set.params.lumaVarianceFloor))
      throw InputError(source + ": luma variance floor must be non-negative");
  }
  if (version >= 4) {
    b.set.params.intensitySpread = r.f64("intensity spread");
    if (!(b.set.params.intensitySpread >= 0) || !std::isfinite(b.set.params.intensitySpread))
      throw InputError(source + ": intensity spread must be non-negative");
  }
  if (tableSize != ColorMap::kCells)
    throw InputError(source + ": table size " + std::to_string(tableSize) + " (expected 2097152)");
  for (int k = 0; k < n; ++k) {
    const std::string field = "color " + std::to_string(k + 1);
    const uint8_t len = r.u8("color name length");
    if (len == 0 || len > kMaxName)
      throw InputError(source + ": " + field + ": bad name length " + std::to_string(len));
    const uint8_t* np = r.take(len, "color name");
    std::string name(reinterpret_cast<const char*>(np), len);
    Rgb rgb;
    rgb.r = r.u8("display color");
    rgb.g = r.u8("display color");
    rgb.b = r.u8("display color");
    const uint8_t flags = r.u8("flags");
    const uint64_t count = r.u64("count");
    std::array<double, 3> mean{}, var{};
    for (auto& m : mean) m = r.f64("mean");
    for (auto& v : var) v = r.f64("variance");
    if (flags & ~kKnownFlags)
      throw InputError(source + ": " + field + ": flags 0x" + hex2(flags) + " has undefined bits (only 0x03 defined)");
    checkMoments(count, mean, var, source + ": " + field);
    Label l;
    try {
      l = b.set.add(name, rgb);
    } catch (const InputError& e) {
      throw InputError(source + ": " + field + ": " + e.what());
    }
    ColorModel& c = b.set.at(l);
    c.enabled = flags & 1;
    c.valid = flags & 2;
    c.stats = GaussStats::fromMoments(count, mean, var);
  }
  b.corrections.clear();
  if (version >= 3) decodeCorrections(in, r, tableOffset, source, b);
  if (r.pos() != tableOffset)
    throw InputError(source + ": table offset " + std::to_string(tableOffset) + " does not follow the color records (" +
                     std::to_string(r.pos()) + ")");
  if (static_cast<size_t>(tableOffset) + tableSize != body)
    throw InputError(source + ": file size " + std::to_string(in.size()) + " does not match header (expected " +
                     std::to_string(size_t{tableOffset} + tableSize + 4) + ")");
  std::memcpy(b.map.data(), in.data() + tableOffset, tableSize);
  checkTableLabels(b, source);
  // The stored table already holds them; applying again keeps a hand-edited
  // list and table from disagreeing.
  applyCorrections(b.corrections, b.map);
}

void decodeCorrections(const std::vector<uint8_t>& in, LeReader& r, size_t tableOffset, const std::string& source,
                       MapBundle& b) {
  if (tableOffset < r.pos() || tableOffset > r.pos() + r.left())
    throw InputError(source + ": table offset " + std::to_string(tableOffset) + " does not follow the color records (" +
                     std::to_string(r.pos()) + ")");
  // Read only up to the table, so a count too large is reported as a truncated
  // correction rather than read from the table's bytes.
  LeReader s(in.data(), tableOffset, r.pos());
  const uint32_t n = s.u32("correction count");
  for (uint32_t k = 0; k < n; ++k) {
    const std::string field = "correction " + std::to_string(k + 1);
    if (!s.ok(8))
      throw InputError(source + ": " + field + " of " + std::to_string(n) + ": truncated (the table starts at " +
                       std::to_string(tableOffset) + ")");
    MapCorrection c;
    c.label = s.u8("correction label");
    const uint8_t* reserved = s.take(3, "correction reserved bytes");
    if (reserved[0] || reserved[1] || reserved[2])
      throw InputError(source + ": " + field + ": reserved bytes must be 0");
    const uint32_t cells = s.u32("correction cell count");
    if (cells > ColorMap::kCells)
      throw InputError(source + ": " + field + ": " + std::to_string(cells) + " cells (at most 2097152)");
    if (!s.ok(size_t{cells} * 4))
      throw InputError(source + ": " + field + ": truncated (" + std::to_string(cells) + " cells declared, " +
                       std::to_string(s.left() / 4) + " before the table)");
    c.cells.resize(cells);
    for (uint32_t& cell : c.cells) cell = s.u32("correction cell");
    b.corrections.push_back(std::move(c));
  }
  checkCorrections(b.corrections, b.set.size(), source);
  r = s;
}

}  // namespace

void saveCpmap(const std::string& path, const MapBundle& bundle) {
  const std::vector<uint8_t> bytes = encodeCpmap(bundle);
  writeFileAtomic(path, bytes.data(), bytes.size());
}

MapBundle loadCpmap(const std::string& path) {
  return decodeCpmap(readFileBytes(path), path);
}

ColorFormat cpmapFormat() {
  ColorFormat f;
  f.name = "cpmap";
  f.runFile = "colormap.cpmap";
  f.summary = "chromaplan map: statistics and table (a verified copy)";
  f.encode = [](const MapBundle& b, const FormatOptions&) { return Encoded{encodeCpmap(b), {}}; };
  f.decode = [](const std::vector<uint8_t>& bytes, const std::string& source, const FormatOptions&) {
    return Decoded{decodeCpmap(bytes, source), {}};
  };
  return f;
}

}  // namespace cp::color
