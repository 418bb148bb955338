#include "chromaplan/color/cpmap_io.hpp"

#include <cmath>
#include <cstring>

#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp::color {

namespace {

constexpr uint8_t kMagic[8] = {'C', 'P', 'M', 'A', 'P', 0x1A, '\n', 0};
constexpr size_t kFixedHeader = 40;
constexpr size_t kMaxName = 64;

// Little-endian writer/reader; explicit byte order keeps files portable.
struct Writer {
  std::vector<uint8_t> out;
  void u8(uint8_t v) { out.push_back(v); }
  void u16(uint16_t v) {
    for (int i = 0; i < 2; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void u32(uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void u64(uint64_t v) {
    for (int i = 0; i < 8; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void f64(double d) {
    uint64_t v;
    std::memcpy(&v, &d, 8);
    u64(v);
  }
  void bytes(const void* p, size_t n) {
    out.insert(out.end(), static_cast<const uint8_t*>(p), static_cast<const uint8_t*>(p) + n);
  }
};

struct Reader {
  const std::vector<uint8_t>& in;
  size_t pos;
  size_t end;
  const std::string& source;
  void need(size_t n, const char* field) {
    if (pos + n > end) throw InputError(source + ": truncated header while reading " + field);
  }
  uint8_t u8(const char* f) {
    need(1, f);
    return in[pos++];
  }
  uint16_t u16(const char* f) {
    need(2, f);
    uint16_t v = static_cast<uint16_t>(in[pos] | (in[pos + 1] << 8));
    pos += 2;
    return v;
  }
  uint32_t u32(const char* f) {
    need(4, f);
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(in[pos + i]) << (8 * i);
    pos += 4;
    return v;
  }
  uint64_t u64(const char* f) {
    need(8, f);
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(in[pos + i]) << (8 * i);
    pos += 8;
    return v;
  }
  double f64(const char* f) {
    uint64_t v = u64(f);
    double d;
    std::memcpy(&d, &v, 8);
    return d;
  }
};

}  // namespace

std::vector<uint8_t> encodeCpmap(const MapBundle& b) {
  Writer w;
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
  const size_t offsetPos = w.out.size();
  w.u32(0);  // table offset, patched below
  w.u32(static_cast<uint32_t>(ColorMap::kCells));
  w.f64(b.set.params.lumaVarianceFloor);  // version 2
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
  const uint32_t tableOffset = static_cast<uint32_t>(w.out.size());
  for (int i = 0; i < 4; ++i) w.out[offsetPos + i] = static_cast<uint8_t>(tableOffset >> (8 * i));
  w.bytes(b.map.data(), ColorMap::kCells);
  w.u32(crc32(w.out.data(), w.out.size()));
  return w.out;
}

MapBundle decodeCpmap(const std::vector<uint8_t>& in, const std::string& source) {
  if (in.size() < kFixedHeader + 4)
    throw InputError(source + ": file too small for a .cpmap (" + std::to_string(in.size()) + " bytes)");
  if (std::memcmp(in.data(), kMagic, 8) != 0) throw InputError(source + ": bad magic, not a .cpmap file");
  // Size check first so truncation is reported as such rather than as a checksum error.
  {
    Reader peek{in, 32, in.size(), source};
    const uint64_t expected = uint64_t{peek.u32("table offset")} + peek.u32("table size") + 4;
    if (expected != in.size())
      throw InputError(source + ": file has " + std::to_string(in.size()) + " bytes but its header implies " +
                       std::to_string(expected) + " (truncated or not a .cpmap)");
  }
  const size_t body = in.size() - 4;
  uint32_t stored = 0;
  for (int i = 0; i < 4; ++i) stored |= static_cast<uint32_t>(in[body + i]) << (8 * i);
  if (crc32(in.data(), body) != stored) throw InputError(source + ": checksum mismatch (file is corrupt or truncated)");

  Reader r{in, 8, body, source};
  const uint16_t version = r.u16("version");
  if (version != 1 && version != kCpmapVersion)
    throw InputError(source + ": unsupported version " + std::to_string(version) + " (this build reads 1 and 2)");
  MapBundle b;
  const uint8_t space = r.u8("color space");
  if (space > 1) throw InputError(source + ": unknown color space " + std::to_string(space));
  b.set.convention = static_cast<YcbcrConvention>(space);
  const uint8_t bits = r.u8("bits per channel");
  if (bits != 7) throw InputError(source + ": bits per channel is " + std::to_string(bits) + ", only 7 supported");
  const uint8_t n = r.u8("color count");
  if (n > kMaxColors) throw InputError(source + ": color count " + std::to_string(n) + " exceeds 31");
  r.pos += 3;
  b.set.params.unknownBound = r.f64("unknown bound");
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
  if (tableSize != ColorMap::kCells)
    throw InputError(source + ": table size " + std::to_string(tableSize) + " (expected 2097152)");
  for (int k = 0; k < n; ++k) {
    const std::string field = "color " + std::to_string(k + 1);
    const uint8_t len = r.u8("color name length");
    if (len == 0 || len > kMaxName)
      throw InputError(source + ": " + field + ": bad name length " + std::to_string(len));
    r.need(len, "color name");
    std::string name(reinterpret_cast<const char*>(in.data() + r.pos), len);
    r.pos += len;
    Rgb rgb;
    rgb.r = r.u8("display color");
    rgb.g = r.u8("display color");
    rgb.b = r.u8("display color");
    const uint8_t flags = r.u8("flags");
    const uint64_t count = r.u64("count");
    std::array<double, 3> mean{}, var{};
    for (auto& m : mean) m = r.f64("mean");
    for (auto& v : var) v = r.f64("variance");
    for (int ch = 0; ch < 3; ++ch)
      if (!std::isfinite(mean[ch]) || !std::isfinite(var[ch]) || var[ch] < 0)
        throw InputError(source + ": " + field + " ('" + name + "'): non-finite mean or negative variance");
    // The set stores count * variance; it must stay finite to be written back.
    for (int ch = 0; ch < 3; ++ch)
      if (!std::isfinite(var[ch] * static_cast<double>(count)))
        throw InputError(source + ": " + field + " ('" + name + "'): variance too large for the count");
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
  if (r.pos != tableOffset)
    throw InputError(source + ": table offset " + std::to_string(tableOffset) + " does not follow the color records (" +
                     std::to_string(r.pos) + ")");
  if (static_cast<size_t>(tableOffset) + tableSize != body)
    throw InputError(source + ": file size " + std::to_string(in.size()) + " does not match header (expected " +
                     std::to_string(size_t{tableOffset} + tableSize + 4) + ")");
  std::memcpy(b.map.data(), in.data() + tableOffset, tableSize);
  checkTableLabels(b, source);
  return b;
}

void saveCpmap(const std::string& path, const MapBundle& bundle) {
  const std::vector<uint8_t> bytes = encodeCpmap(bundle);
  writeFileAtomic(path, bytes.data(), bytes.size());
}

MapBundle loadCpmap(const std::string& path) {
  return decodeCpmap(readFileBytes(path), path);
}

}  // namespace cp::color
