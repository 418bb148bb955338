// Undo/redo for the world editor: a command stack of whole-World snapshots.
// Worlds are small (tens of objects), so snapshots are simpler and safer than
// per-field inverse commands.
#pragma once

#include <deque>
#include <string>

#include "chromaplan/world/world.hpp"

namespace cp::views {

class EditHistory {
 public:
  explicit EditHistory(size_t limit = 256) : limit_(limit) {}
  // Records the state *before* an edit labelled `what`; clears the redo stack.
  void push(const World& before, const std::string& what);
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  const std::string& undoLabel() const;
  const std::string& redoLabel() const;
  // Swap `current` with the top of the respective stack.
  bool undo(World& current);
  bool redo(World& current);
  void clear() {
    undo_.clear();
    redo_.clear();
  }
  size_t undoDepth() const { return undo_.size(); }

 private:
  struct Entry {
    World world;
    std::string what;
  };
  size_t limit_;
  std::deque<Entry> undo_, redo_;
};

}  // namespace cp::views
