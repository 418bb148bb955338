// Undo/redo for the world editor: a command stack of whole-World snapshots.
// Worlds are small (tens of objects), so snapshots are simpler and safer than
// per-field inverse commands.
// Every state the history can return to has a revision number, so the document can
// tell whether undo/redo brought it back to the state it was saved (or run) in.
#pragma once

#include <cstdint>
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
  // Forgets both stacks; the current state gets a new revision (a new world was set).
  void clear() {
    undo_.clear();
    redo_.clear();
    revision_ = ++lastRevision_;
  }
  size_t undoDepth() const { return undo_.size(); }
  // The current state's revision: a new one after each push, the earlier one after
  // undo or redo. Never reused, not even across clear().
  uint64_t revision() const { return revision_; }

 private:
  struct Entry {
    World world;
    std::string what;
    uint64_t revision;
  };
  size_t limit_;
  uint64_t revision_ = 0, lastRevision_ = 0;
  std::deque<Entry> undo_, redo_;
};

}  // namespace cp::views
