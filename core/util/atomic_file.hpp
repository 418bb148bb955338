// Atomic file writes: content goes to a temporary file in the destination
// directory, is flushed and fsync'ed, then renamed over the target. A crash or
// error never leaves a half-written file at the destination.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "chromaplan/util/read_file.hpp"  // readFileBytes/readFileText, formerly declared here

namespace cp {

// Throws InputError unless `path` is absent or a regular file: --force may
// replace a regular file, never a device, FIFO, socket, symlink or directory
// (rename() would silently turn /dev/null into a regular file).
void checkReplaceable(const std::string& path);

// Writes bytes atomically. Throws InputError if the target is not replaceable
// (checkReplaceable) and std::runtime_error on I/O failure (the target is untouched).
void writeFileAtomic(const std::string& path, const void* data, size_t size);
void writeFileAtomic(const std::string& path, const std::string& content);

// Creates a directory (and parents). Throws InputError if the path exists and is not a directory.
void ensureDirectory(const std::string& path);

// A directory whose contents are committed as one set: files are written into
// a sibling staging directory, then commit() swaps it with the target in one
// atomic rename (renameat2 RENAME_EXCHANGE), so a kill at any moment leaves
// the target wholly old or wholly new. The old contents are then deleted.
class StagedDirectory {
 public:
  // `target` may be absent or empty. If it holds files, `replace` must be set
  // and every entry must be a regular file named in `ownNames` (files the tool
  // writes); anything else is refused with InputError, so a user's files are
  // never deleted. Creates the parent directories and the staging directory.
  StagedDirectory(std::string target, bool replace, const std::vector<std::string>& ownNames);
  ~StagedDirectory();  // removes the staging directory unless committed
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::string& path() const { return staging_; }  // write the files here
  const std::string& target() const { return target_; }
  // fsyncs the staged files, swaps them into place and removes the old set.
  void commit();

 private:
  std::string target_, staging_;
  bool committed_ = false;
};

}  // namespace cp
