// libFuzzer target: .cplog run logs (cp::RunLogReader), read to the end the way
// `chromaplan replay` does.
//
// The reader takes a path, so the input goes into a memfd and the reader opens
// /proc/self/fd/N (no files on disk, nothing shared between fuzzer processes).
// Each input is read twice: as it is, and with every CRC-32 it frames (the header
// (version 2: the whole header's) and each record's) recomputed, so mutations get past the checksums.
#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <string>
#include <vector>

#include "chromaplan/stream/run_log.hpp"
#include "chromaplan/util/crc32.hpp"
#include "chromaplan/util/errors.hpp"
#include "fuzz_common.hpp"

namespace {

uint64_t getLe(const std::vector<uint8_t>& b, size_t at, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(b[at + i]) << (8 * i);
  return v;
}

void putCrc(std::vector<uint8_t>& b, size_t from, size_t len) {
  const uint32_t crc = cp::crc32(b.data() + from, len);
  for (int i = 0; i < 4; ++i) b[from + len + i] = static_cast<uint8_t>(crc >> (8 * i));
}

// Recomputes the CRCs along the layout of docs/log-format.md as far as the lengths fit.
void repairCrcs(std::vector<uint8_t>& b) {
  constexpr size_t kHeader = 24, kRecordHead = 16;
  if (b.size() < kHeader) return;
  const uint64_t mlen = getLe(b, 16, 8);
  if (mlen > b.size() - kHeader || b.size() - kHeader - mlen < 4) return;
  if (getLe(b, 8, 4) >= 2) {  // version 2: the header CRC covers the fixed header bytes and the metadata
    uint32_t crc = cp::crc32(b.data(), kHeader);
    crc = cp::crc32(b.data() + kHeader, static_cast<size_t>(mlen), crc);
    for (int i = 0; i < 4; ++i) b[kHeader + mlen + i] = static_cast<uint8_t>(crc >> (8 * i));
  } else {
    putCrc(b, kHeader, static_cast<size_t>(mlen));
  }
  size_t pos = kHeader + static_cast<size_t>(mlen) + 4;
  while (b.size() - pos >= kRecordHead) {
    const uint64_t len = getLe(b, pos + 8, 8);
    const size_t left = b.size() - pos - kRecordHead;
    if (len > left || left - len < 4) return;
    putCrc(b, pos + kRecordHead, static_cast<size_t>(len));
    pos += kRecordHead + static_cast<size_t>(len) + 4;
  }
}

class MemFile {
 public:
  MemFile() : fd_(memfd_create("fuzz.cplog", 0)) {
    if (fd_ < 0) cp::fuzz::oracleFailed("memfd_create failed");
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  const std::string& write(const std::vector<uint8_t>& b) {
    if (ftruncate(fd_, 0) != 0 || pwrite(fd_, b.data(), b.size(), 0) != static_cast<ssize_t>(b.size()))
      cp::fuzz::oracleFailed("writing the memfd failed");
    return path_;
  }

 private:
  int fd_;
  std::string path_;
};

void readAll(const std::string& path) {
  try {
    cp::RunLogReader reader(path);
    cp::LogRecord rec;
    while (reader.next(rec)) {
    }
  } catch (const cp::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static MemFile file;
  std::vector<uint8_t> bytes(data, data + size);
  readAll(file.write(bytes));
  std::vector<uint8_t> repaired = bytes;
  repairCrcs(repaired);
  if (repaired != bytes) readAll(file.write(repaired));
  return 0;
}
