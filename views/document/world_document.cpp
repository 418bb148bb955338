#include "chromaplan/views/document/world_document.hpp"

#include <algorithm>
#include <filesystem>

#include "chromaplan/util/errors.hpp"

#include "chromaplan/world/world_io.hpp"

namespace cp::views {

void WorldDocument::notify(DocumentChange c) const {
  if (listener_) listener_(c);
}

void WorldDocument::set(const World& w, const std::string& path) {
  world_ = w;
  path_ = path;
  history_.clear();
  mapEditor_.clear();
  undoOrder_.clear();
  redoOrder_.clear();
  pendingBefore_.reset();
  selected_ = -1;
  selectedColor_ = -1;
  uncommitted_ = false;
  savedRevision_ = history_.revision();
  recheck();
}

void WorldDocument::load(const std::string& path) {
  // exists() is false without an error code for a missing file or a dangling link; any
  // other failure (no permission on a directory) is left to loadWorld's OS error.
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) && !ec) throw InputError("file not found: " + path);
  set(loadWorld(path), path);
}

void WorldDocument::save(const std::string& path) {
  saveWorld(world_, path);
  path_ = path;
  // Saved mid-gesture (uncommitted_), the document stays dirty: the gesture's end is a new revision.
  savedRevision_ = history_.revision();
}

std::vector<int> WorldDocument::violatingObjects() const {
  std::vector<int> out;
  for (const auto& v : violations_) {
    for (int i : {v.objectA, v.objectB})
      if (i >= 0 && std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
  }
  std::sort(out.begin(), out.end());
  return out;
}

int WorldDocument::objectIndex(const std::string& id) const {
  for (int i = 0; i < static_cast<int>(world_.objects.size()); ++i)
    if (world_.objects[i].id == id) return i;
  return -1;
}

int WorldDocument::colorIndex(const std::string& name) const {
  for (size_t i = 0; i < world_.colors.size(); ++i)
    if (world_.colors[i].name == name) return static_cast<int>(i);
  return -1;
}

void WorldDocument::selectColor(int colorIndex) {
  if (colorIndex < 0 || colorIndex >= static_cast<int>(world_.colors.size())) colorIndex = -1;
  if (colorIndex == selectedColor_) return;
  selectedColor_ = colorIndex;
  notify(DocumentChange::ColorSelection);
}

void WorldDocument::worldChanged() {
  uncommitted_ = true;
  recheck();
}

void WorldDocument::recheck() {
  checkError_.clear();
  try {
    violations_ = checkConstraints(world_);
  } catch (const std::exception& e) {
    violations_.clear();
    checkError_ = e.what();
  }
  if (selected_ >= static_cast<int>(world_.objects.size())) selected_ = -1;
  notify(DocumentChange::World);
}

void WorldDocument::pushed(char kind) {
  undoOrder_.push_back(kind);
  redoOrder_.clear();
}

void WorldDocument::edit(const std::string& what, const std::function<void(World&)>& f) {
  history_.push(world_, what);
  pushed('w');
  f(world_);
  uncommitted_ = false;
  recheck();
}

void WorldDocument::endContinuousEdit(const std::string& what, bool edited) {
  if (edited && pendingBefore_) {
    history_.push(*pendingBefore_, what);
    pushed('w');
    uncommitted_ = false;
  }
  pendingBefore_.reset();
}

bool WorldDocument::moveObject(const std::string& id, double dx, double dy) {
  const int i = objectIndex(id);
  if (i < 0) return false;
  edit("move " + id, [&](World& w) {
    w.objects[i].pose.x += dx;
    w.objects[i].pose.y += dy;
  });
  selected_ = i;
  return true;
}

bool WorldDocument::addCorrection(color::MapCorrection c, const std::string& what) {
  if (!mapEditor_.add(std::move(c), what)) return false;
  pushed('m');
  notify(DocumentChange::MapCorrections);
  return true;
}

// Moves the top step of `from` to `to` (undo: from the undo order to the redo order).
// A step the history no longer holds (EditHistory drops the oldest past its limit) is skipped.
bool WorldDocument::step(std::vector<char>& from, std::vector<char>& to, bool undo) {
  while (!from.empty()) {
    const char kind = from.back();
    from.pop_back();
    const bool done = kind == 'm' ? (undo ? mapEditor_.undo() : mapEditor_.redo())
                                  : (undo ? history_.undo(world_) : history_.redo(world_));
    if (!done) continue;
    to.push_back(kind);
    if (kind == 'm') {
      notify(DocumentChange::MapCorrections);
    } else {
      uncommitted_ = false;
      recheck();
    }
    return true;
  }
  return false;
}

bool WorldDocument::undo() {
  return step(undoOrder_, redoOrder_, true);
}

bool WorldDocument::redo() {
  return step(redoOrder_, undoOrder_, false);
}

const std::string& WorldDocument::undoLabel() const {
  if (!undoOrder_.empty() && undoOrder_.back() == 'm') return mapEditor_.undoLabel();
  return history_.undoLabel();
}

const std::string& WorldDocument::redoLabel() const {
  if (!redoOrder_.empty() && redoOrder_.back() == 'm') return mapEditor_.redoLabel();
  return history_.redoLabel();
}

}  // namespace cp::views
