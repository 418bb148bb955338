// The map corrections made in this session (issue 11): "add to color X" and
// "remove from map" edits painted in the pixel inspector on top of the map
// shown (a run's models at the current frame, or a loaded map), with their own
// undo and redo. The WorldDocument orders them with the world edits, so one
// Edit > Undo (Ctrl+Z) undoes whichever came last.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "chromaplan/color/map_corrections.hpp"

namespace cp::views {

class MapEditor {
 public:
  // Forgets the corrections and both stacks (a new world or map).
  void clear();
  // Appends one correction; clears the redo stack. An edit without cells is ignored (false).
  bool add(color::MapCorrection c, const std::string& what);
  bool undo();
  bool redo();
  bool canUndo() const { return !corrections_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  const std::string& undoLabel() const;
  const std::string& redoLabel() const;

  const color::MapCorrections& corrections() const { return corrections_; }
  // Changes with every add, undo, redo and clear: views re-segment when it moves.
  uint64_t revision() const { return revision_; }

 private:
  color::MapCorrections corrections_;
  std::vector<std::string> labels_;  // one per correction
  std::vector<std::pair<color::MapCorrection, std::string>> redo_;
  uint64_t revision_ = 0;
};

}  // namespace cp::views
