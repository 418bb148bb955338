#include "chromaplan/views/file_dialog.hpp"

#include <imgui.h>

#include <cstdio>
#include <filesystem>

namespace cp::views {

namespace fs = std::filesystem;

void FileDialog::open(const std::string& title, const std::string& start, std::vector<FileFilter> filters, bool save) {
  title_ = title;
  filters_ = std::move(filters);
  filters_.push_back({"All files", {}});
  filter_ = 0;
  save_ = save;
  requested_ = true;
  error_.clear();
  nameBuf_[0] = 0;
  const PathChoice c = resolveTypedPath(start.empty() ? "." : start, ".");
  std::string dir = c.path;
  if (c.kind != PathChoice::Kind::Directory) {
    dir = parentDirectory(c.path);
    std::snprintf(nameBuf_, sizeof nameBuf_, "%s", fs::path(c.path).filename().string().c_str());
  }
  goTo(dir);
}

void FileDialog::refresh() {
  listing_ = listDirectory(dirBuf_, filters_.empty() ? std::vector<std::string>{} : filters_[filter_].extensions);
  std::snprintf(dirBuf_, sizeof dirBuf_, "%s", listing_.dir.c_str());
}

void FileDialog::goTo(const std::string& dir) {
  std::snprintf(dirBuf_, sizeof dirBuf_, "%s", dir.c_str());
  refresh();
  error_.clear();  // the listing shows its own error
}

void FileDialog::typeName(const std::string& name) {
  std::snprintf(nameBuf_, sizeof nameBuf_, "%s", name.c_str());
}

bool FileDialog::chooseFilter(size_t i) {
  if (i >= filters_.size()) return false;
  filter_ = i;
  refresh();
  return true;
}

std::optional<std::string> FileDialog::accept(const std::string& typed) {
  if (typed.empty()) {
    error_ = save_ ? "type a file name" : "pick a file";
    return std::nullopt;
  }
  const PathChoice c = resolveTypedPath(typed, listing_.dir);
  switch (c.kind) {
    case PathChoice::Kind::Directory:
      goTo(c.path);
      nameBuf_[0] = 0;
      return std::nullopt;
    case PathChoice::Kind::File:
      return c.path;
    case PathChoice::Kind::Missing:
      std::error_code ec;
      if (save_ && fs::is_directory(parentDirectory(c.path), ec)) return c.path;
      error_ = (save_ ? "no such directory: " + parentDirectory(c.path) : "file not found: " + c.path);
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<std::string> FileDialog::draw(const std::function<bool(const char*)>& button) {
  shown_ = false;
  if (requested_) {
    ImGui::OpenPopup(title_.c_str());
    requested_ = false;
  }
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowSize(ImVec2(em * 42, em * 30), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title_.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) return std::nullopt;
  shown_ = true;
  std::optional<std::string> chosen;
  if (button("Up")) {
    goTo(parentDirectory(listing_.dir));
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputText("##dir", dirBuf_, sizeof dirBuf_, ImGuiInputTextFlags_EnterReturnsTrue))
    chosen = accept(dirBuf_);
  // The listing: one click enters a directory or puts a file's name in the name field; a
  // double click on a file chooses it.
  const float footer = ImGui::GetFrameHeightWithSpacing() * 3 + ImGui::GetTextLineHeightWithSpacing();
  if (ImGui::BeginChild("##entries", ImVec2(0, -footer), true)) {
    if (!listing_.error.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", listing_.error.c_str());
    std::optional<std::string> enter;
    for (const FileEntry& e : listing_.entries) {
      const std::string label = e.directory ? "[dir]  " + e.name + "/" : "       " + e.name;
      const bool selected = !e.directory && e.name == nameBuf_;
      if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
        if (e.directory) {
          enter = (fs::path(listing_.dir) / e.name).string();
        } else {
          typeName(e.name);
          if (ImGui::IsMouseDoubleClicked(0)) chosen = accept(e.name);
        }
      }
      if (!e.directory && ImGui::IsItemHovered()) ImGui::SetTooltip("%s: %ju bytes", e.name.c_str(), e.size);
    }
    if (listing_.entries.empty() && listing_.error.empty()) ImGui::TextDisabled("(no matching files)");
    if (enter) goTo(*enter);
  }
  ImGui::EndChild();
  ImGui::SetNextItemWidth(-em * 14);
  if (ImGui::InputText("##name", nameBuf_, sizeof nameBuf_, ImGuiInputTextFlags_EnterReturnsTrue))
    chosen = accept(nameBuf_);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::BeginCombo("##filter", filters_[filter_].label.c_str())) {
    for (size_t i = 0; i < filters_.size(); ++i)
      if (ImGui::Selectable(filters_[i].label.c_str(), i == filter_)) chooseFilter(i);
    ImGui::EndCombo();
  }
  if (!error_.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", error_.c_str());
    ImGui::PopTextWrapPos();
  } else {
    ImGui::TextDisabled("%zu entries in %s", listing_.entries.size(), listing_.dir.c_str());
  }
  if (button(save_ ? "Save" : "Open")) chosen = accept(nameBuf_);
  ImGui::SameLine();
  const bool cancel = button("Cancel");
  if (chosen || cancel) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return cancel ? std::nullopt : chosen;
}

}  // namespace cp::views
