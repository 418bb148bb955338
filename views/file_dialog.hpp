// The workbench's file dialog: a modal with the directory's entries (directories first),
// an Up button, an editable directory path, a file name field and a filter by extension.
// ImGui has no file dialog and Debian packages none for its ImGui 1.86, so this is ours;
// the listing and what a typed path means are GUI-free (views/document/file_listing.hpp).
// Errors (a directory that cannot be read, a file that does not exist) are shown in the
// dialog, never thrown. No ImGui in this header.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/views/document/file_listing.hpp"

namespace cp::views {

struct FileFilter {
  std::string label;                    // "Worlds (*.json)"
  std::vector<std::string> extensions;  // {".json"}; empty: all files
};

class FileDialog {
 public:
  // Opens on the next draw(). `start`: a file (its directory is listed and its name
  // filled in) or a directory; "" is the working directory. `save`: the chosen file may
  // not exist yet (the caller asks before replacing one).
  void open(const std::string& title, const std::string& start, std::vector<FileFilter> filters, bool save = false);
  // Draws the modal while open; returns the chosen path (absolute) once. `button` draws a
  // button and says whether it was pressed (the Workbench's modalButton, so scripts can press it).
  std::optional<std::string> draw(const std::function<bool(const char*)>& button);
  bool shown() const { return shown_; }  // drawn in the last frame
  const std::string& title() const { return title_; }

  // What the user can do, for the --script test: type a name (or path) into the name
  // field, go to a directory, pick a filter; and what the listing holds.
  void typeName(const std::string& name);
  void goTo(const std::string& dir);
  bool chooseFilter(size_t i);
  const DirectoryListing& listing() const { return listing_; }
  const std::string& error() const { return error_; }

 private:
  void refresh();
  // The name field (or the path field): a directory is entered, a file is chosen.
  std::optional<std::string> accept(const std::string& typed);

  std::string title_;
  std::vector<FileFilter> filters_;
  size_t filter_ = 0;
  bool save_ = false, requested_ = false, shown_ = false;
  DirectoryListing listing_;
  std::string error_;
  char dirBuf_[1024] = {0};
  char nameBuf_[512] = {0};
};

}  // namespace cp::views
