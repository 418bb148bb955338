// The world being edited, without any GL, VTK or ImGui: the world, its file path,
// the dirty flag, the constraint violations, undo/redo and the selection (object
// and color). The Workbench draws it; tests drive it directly (label core).
// Every change is reported to one listener, so views follow the document instead
// of each caller remembering to refresh them.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/views/document/edit_history.hpp"
#include "chromaplan/views/document/map_editor.hpp"
#include "chromaplan/world/constraints.hpp"
#include "chromaplan/world/world.hpp"

namespace cp::views {

enum class DocumentChange {
  World,           // the world's content (edit, undo, redo, load, a drag step)
  ColorSelection,  // selectedColor()
  MapCorrections,  // mapEditor()'s corrections (add, undo, redo)
};

class WorldDocument {
 public:
  using Listener = std::function<void(DocumentChange)>;
  void setListener(Listener l) { listener_ = std::move(l); }

  // Replaces the world: clean, no history, nothing selected.
  void set(const World& w, const std::string& path);
  // loadWorld / saveWorld (atomic). Throw InputError; on error the document is unchanged.
  // A path that does not exist is "file not found: PATH"; other failures keep the OS error.
  void load(const std::string& path);
  void save(const std::string& path);

  const World& world() const { return world_; }
  const std::string& path() const { return path_; }
  // Changed since the last load or save. Follows the undo history: undo back to the
  // saved state is clean again, redo away from it dirty.
  bool dirty() const { return changedSince(savedRevision_); }
  // The world's state as an undo-history revision, and whether the world differs from the
  // state of revision `r` (a drag in progress counts as a change). The Workbench marks a
  // run stale with these.
  uint64_t revision() const { return history_.revision(); }
  bool changedSince(uint64_t r) const { return uncommitted_ || history_.revision() != r; }
  const std::vector<ConstraintViolation>& violations() const { return violations_; }
  // Why the last constraint check threw (empty if it did not); violations() is then empty.
  const std::string& checkError() const { return checkError_; }
  // Objects named by any violation, sorted, each once.
  std::vector<int> violatingObjects() const;
  int objectIndex(const std::string& id) const;   // -1 if no such object
  int colorIndex(const std::string& name) const;  // -1 if the world has no such color

  int selected() const { return selected_; }
  void select(int objectIndex) { selected_ = objectIndex; }
  // World::colors index, -1 = none; out of range selects none. Reported only if it changes.
  int selectedColor() const { return selectedColor_; }
  void selectColor(int colorIndex);

  // One discrete edit: snapshot for undo, apply, re-check constraints.
  void edit(const std::string& what, const std::function<void(World&)>& f);
  bool moveObject(const std::string& id, double dx, double dy);  // selects it; false if no such id
  // Undo and redo the last world edit or map correction, whichever came last.
  bool undo();
  bool redo();
  bool canUndo() const { return !undoOrder_.empty(); }
  bool canRedo() const { return !redoOrder_.empty(); }
  const std::string& undoLabel() const;
  const std::string& redoLabel() const;
  const EditHistory& history() const { return history_; }

  // Map corrections painted in the pixel inspector: one undo step each. They do not
  // make the world dirty (the world file does not hold them; they are exported with the map).
  bool addCorrection(color::MapCorrection c, const std::string& what);
  const MapEditor& mapEditor() const { return mapEditor_; }

  // Continuous edits (a drag widget): the caller changes mutableWorld() in place and
  // calls worldChanged() after each step. beginContinuousEdit() snapshots the world
  // when the widget activates; endContinuousEdit() records one undo step for the whole
  // gesture if anything changed, and none if it was only a click.
  World& mutableWorld() { return world_; }
  void worldChanged();
  void beginContinuousEdit() { pendingBefore_ = world_; }
  void endContinuousEdit(const std::string& what, bool edited);

 private:
  void notify(DocumentChange c) const;
  void recheck();          // constraints, selection, listener
  void pushed(char kind);  // a new undo step of kind 'w' (world) or 'm' (map)
  bool step(std::vector<char>& from, std::vector<char>& to, bool undo);

  World world_;
  std::string path_;
  uint64_t savedRevision_ = 0;
  bool uncommitted_ = false;  // worldChanged() since the last undo step (a gesture in progress)
  std::vector<ConstraintViolation> violations_;
  std::string checkError_;
  EditHistory history_;
  MapEditor mapEditor_;
  std::vector<char> undoOrder_, redoOrder_;  // 'w' or 'm' per step, the last on top
  std::optional<World> pendingBefore_;
  int selected_ = -1;
  int selectedColor_ = -1;
  Listener listener_;
};

}  // namespace cp::views
