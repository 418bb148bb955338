#include "chromaplan/views/document/edit_history.hpp"

namespace cp::views {
namespace {
const std::string kEmpty;
}

void EditHistory::push(const World& before, const std::string& what) {
  undo_.push_back({before, what, revision_});
  revision_ = ++lastRevision_;
  while (undo_.size() > limit_) undo_.pop_front();
  redo_.clear();
}

const std::string& EditHistory::undoLabel() const {
  return undo_.empty() ? kEmpty : undo_.back().what;
}
const std::string& EditHistory::redoLabel() const {
  return redo_.empty() ? kEmpty : redo_.back().what;
}

bool EditHistory::undo(World& current) {
  if (undo_.empty()) return false;
  redo_.push_back({current, undo_.back().what, revision_});
  current = std::move(undo_.back().world);
  revision_ = undo_.back().revision;
  undo_.pop_back();
  return true;
}

bool EditHistory::redo(World& current) {
  if (redo_.empty()) return false;
  undo_.push_back({current, redo_.back().what, revision_});
  current = std::move(redo_.back().world);
  revision_ = redo_.back().revision;
  redo_.pop_back();
  return true;
}

}  // namespace cp::views
