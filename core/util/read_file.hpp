// Whole-file reads of user input, bounded: only regular files (a FIFO, device or
// directory would block, never end or read as garbage) and at most a size cap, so a
// path like /dev/zero fails at once with a clear message instead of eating memory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cp {

// The default cap for whole-file reads of user input (world JSON, color maps, images,
// JSON statistics): 64 MiB, far above any file chromaplan writes or reads in one piece.
constexpr uint64_t kMaxInputFileBytes = 64ull << 20;

// Throws InputError naming the path unless it is (a symbolic link to) a regular file:
// "does not exist", "is a directory, not a file", "is a FIFO ...", "is a device ...".
void requireRegularFile(const std::string& path);

// Reads a whole regular file of at most `maxBytes` bytes. Throws InputError naming the path
// if it is not a regular file, is larger than `maxBytes` or cannot be read.
std::vector<uint8_t> readFileBytes(const std::string& path, uint64_t maxBytes = kMaxInputFileBytes);
std::string readFileText(const std::string& path, uint64_t maxBytes = kMaxInputFileBytes);

}  // namespace cp
