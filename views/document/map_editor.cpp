#include "chromaplan/views/document/map_editor.hpp"

namespace cp::views {

namespace {
const std::string kEmpty;
}

void MapEditor::clear() {
  corrections_.clear();
  labels_.clear();
  redo_.clear();
  ++revision_;
}

bool MapEditor::add(color::MapCorrection c, const std::string& what) {
  if (c.cells.empty()) return false;
  color::normalize(c);
  corrections_.push_back(std::move(c));
  labels_.push_back(what);
  redo_.clear();
  ++revision_;
  return true;
}

bool MapEditor::undo() {
  if (corrections_.empty()) return false;
  redo_.emplace_back(std::move(corrections_.back()), std::move(labels_.back()));
  corrections_.pop_back();
  labels_.pop_back();
  ++revision_;
  return true;
}

bool MapEditor::redo() {
  if (redo_.empty()) return false;
  corrections_.push_back(std::move(redo_.back().first));
  labels_.push_back(std::move(redo_.back().second));
  redo_.pop_back();
  ++revision_;
  return true;
}

const std::string& MapEditor::undoLabel() const {
  return labels_.empty() ? kEmpty : labels_.back();
}

const std::string& MapEditor::redoLabel() const {
  return redo_.empty() ? kEmpty : redo_.back().second;
}

}  // namespace cp::views
