// What the workbench's file dialog (views/file_dialog.hpp) shows, without ImGui: a
// directory's entries filtered by extension, the parent of a directory, and what a
// typed path means. ImGui has no file dialog and Debian packages none that builds
// against its ImGui 1.86, so the dialog is ours; this part is unit-tested (tests/unit).
// Nothing here throws on a bad path: errors are returned for the dialog to show.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cp::views {

struct FileEntry {
  std::string name;  // file name only
  bool directory = false;
  uintmax_t size = 0;  // bytes; 0 for directories
};

struct DirectoryListing {
  std::string dir;                 // absolute, normalised
  std::vector<FileEntry> entries;  // directories first, then files, each by name (case-insensitive)
  std::string error;               // "" or why the directory could not be listed (the OS error)
};

// True if `name` ends with one of `extensions` (".json", ".cplog", ".tar.gz"; compared
// without case). An empty list matches every name.
bool matchesExtension(const std::string& name, const std::vector<std::string>& extensions);

// The entries of `dir`: every subdirectory, and the files matching `extensions`.
// Names starting with '.' are left out unless showHidden. Entries that cannot be
// inspected (a dangling link) are listed as files of size 0.
DirectoryListing listDirectory(const std::string& dir, const std::vector<std::string>& extensions,
                               bool showHidden = false);

// `path` absolute, without "." / ".." / a trailing separator (it need not exist).
std::string absolutePath(const std::string& path);

// The directory above `dir` (absolute); "/" stays "/".
std::string parentDirectory(const std::string& dir);

// What a path typed into the dialog's path field means, relative paths taken from `base`.
struct PathChoice {
  enum class Kind { Directory, File, Missing } kind = Kind::Missing;
  std::string path;  // absolute, normalised
};
PathChoice resolveTypedPath(const std::string& typed, const std::string& base);

}  // namespace cp::views
