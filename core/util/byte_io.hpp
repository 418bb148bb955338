// Little-endian fixed-width encoding shared by the binary formats (.cpmap,
// .cplog): explicit byte order keeps files identical on every host. Doubles
// are stored as their IEEE-754 binary64 bit pattern.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace cp {

class LeWriter {
 public:
  void u8(uint8_t v) { s_.push_back(static_cast<char>(v)); }
  void u16(uint16_t v) { put(v, 2); }
  void u32(uint32_t v) { put(v, 4); }
  void u64(uint64_t v) { put(v, 8); }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void f64(double d) {
    uint64_t v;
    std::memcpy(&v, &d, 8);
    u64(v);
  }
  void bytes(const void* p, size_t n) { s_.append(static_cast<const char*>(p), n); }
  // Overwrites 4 bytes written earlier (offsets known only after later fields).
  void patchU32(size_t pos, uint32_t v) {
    for (int i = 0; i < 4; ++i) s_[pos + i] = static_cast<char>((v >> (8 * i)) & 0xff);
  }
  size_t size() const { return s_.size(); }
  const uint8_t* data() const { return reinterpret_cast<const uint8_t*>(s_.data()); }
  std::string& str() { return s_; }

 private:
  void put(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) s_.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  }
  std::string s_;
};

// Reads from [p, p + n). A read past the end throws std::length_error naming
// the field; callers turn it into an InputError naming their file and record.
class LeReader {
 public:
  LeReader(const uint8_t* p, size_t n, size_t pos = 0) : p_(p), n_(n), i_(pos) {}
  bool ok(size_t need) const { return i_ <= n_ && n_ - i_ >= need; }
  size_t pos() const { return i_; }
  size_t left() const { return n_ - i_; }
  void skip(size_t n, const char* what) { take(n, what); }
  uint8_t u8(const char* what) { return static_cast<uint8_t>(get(1, what)); }
  uint16_t u16(const char* what) { return static_cast<uint16_t>(get(2, what)); }
  uint32_t u32(const char* what) { return static_cast<uint32_t>(get(4, what)); }
  uint64_t u64(const char* what) { return get(8, what); }
  int32_t i32(const char* what) { return static_cast<int32_t>(u32(what)); }
  double f64(const char* what) {
    const uint64_t v = u64(what);
    double d;
    std::memcpy(&d, &v, 8);
    return d;
  }
  const uint8_t* take(size_t n, const char* what) {
    if (!ok(n)) throw std::length_error(std::string("too short for ") + what);
    const uint8_t* r = p_ + i_;
    i_ += n;
    return r;
  }

 private:
  uint64_t get(int n, const char* what) {
    const uint8_t* b = take(static_cast<size_t>(n), what);
    uint64_t v = 0;
    for (int k = 0; k < n; ++k) v |= static_cast<uint64_t>(b[k]) << (8 * k);
    return v;
  }
  const uint8_t* p_;
  size_t n_, i_;
};

// Single values at a pointer (headers read before the reader's bounds are known).
inline uint32_t loadU32(const uint8_t* p) {
  return LeReader(p, 4).u32("u32");
}
inline uint64_t loadU64(const uint8_t* p) {
  return LeReader(p, 8).u64("u64");
}
// One value appended to a byte vector (a trailing checksum after a bulk copy).
inline void appendU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

}  // namespace cp
