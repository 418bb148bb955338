// Atomic file writes: content goes to a temporary file in the destination
// directory, is flushed and fsync'ed, then renamed over the target. A crash or
// error never leaves a half-written file at the destination.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "chromaplan/util/read_file.hpp"  // readFileBytes/readFileText, formerly declared here

namespace cp {

// Writes bytes atomically. Throws std::runtime_error on I/O failure (the target is untouched).
void writeFileAtomic(const std::string& path, const void* data, size_t size);
void writeFileAtomic(const std::string& path, const std::string& content);

// Creates a directory (and parents). Throws InputError if the path exists and is not a directory.
void ensureDirectory(const std::string& path);

}  // namespace cp
