// File names of per-frame images written by `simulate` and `replay --frames-out`.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace cp::cli {

// prefix + the frame index in 5 digits + suffix, e.g. frame_00042.png: names sort in frame order.
inline std::string numberedFile(const std::string& prefix, uint64_t i, const std::string& suffix) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%05llu", static_cast<unsigned long long>(i));
  return prefix + buf + suffix;
}

}  // namespace cp::cli
