// The menu bar as a list of actions (MenuAction): drawMenuBar draws it, and the --script
// test runs an item by its path through runMenuAction, so "menu File/Open run log" does
// exactly what clicking the item does.
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "chromaplan/views/vtk/field3d_view.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

std::vector<MenuAction> Workbench::menuActions() {
  using K = RecentFile::Kind;
  std::vector<MenuAction> m;
  auto add = [&](const char* menu, const char* label, std::function<void()> run, const char* shortcut = "",
                 bool enabled = true) {
    m.push_back({menu, label, shortcut, enabled, std::nullopt, std::move(run), {}});
    return &m.back();
  };
  auto sep = [&](const char* menu) { m.push_back({menu, "-", "", true, std::nullopt, nullptr, {}}); };
  // ---- File
  add("File", "Open world...", [this] { showOpenDialog(K::World); });
  add("File", "Open run log...", [this] { showOpenDialog(K::RunLog); });
  add("File", "Open color map...", [this] { showOpenDialog(K::ColorMap); });
  // The image is shown in the Camera panel, next to the inspector that uses it.
  add("File", "Open image...", [this] { showOpenDialog(K::Image); });
  for (size_t i = 0; i < recent_.size(); ++i) {
    char label[32];
    std::snprintf(label, sizeof label, "%zu  ", i + 1);
    MenuAction* a =
        add("File/Recent files", (label + std::filesystem::path(recent_[i].path).filename().string()).c_str(),
            [this, i] { openRecent(i); });
    a->tooltip = recent_[i].path;
  }
  if (recent_.empty()) add("File/Recent files", "(none)", nullptr, "", false);
  sep("File");
  add(
      "File", "Save", [this] { saveWorldFile(doc_.path()); }, "Ctrl+S", !doc_.path().empty());
  add("File", "Save as...", [this] {
    dialogSave_ = true;
    fileDialog_.open("Save world as", doc_.path(), {{"Worlds (*.json)", {".json"}}}, true);
  });
  sep("File");
  add(
      "File", "Quit", [this] { requestQuit(); }, "Ctrl+Q");
  // ---- Edit: world edits and map corrections share one history (WorldDocument::undo).
  add(
      "Edit", ("Undo " + doc_.undoLabel()).c_str(), [this] { doc_.undo(); }, "Ctrl+Z", doc_.canUndo());
  add(
      "Edit", ("Redo " + doc_.redoLabel()).c_str(), [this] { doc_.redo(); }, "Ctrl+Y", doc_.canRedo());
  // ---- View
  for (const PanelSpec& s : panelTable()) {
    MenuAction* a = add("View", s.title, [this, p = s.panel] { visible(p) = !visible(p); });
    a->checked = visible(s.panel);
  }
  sep("View");
  add("View", "Tile panels", [this] { setTiled(!tiled_); })->checked = tiled_;
  m.back().tooltip =
      "on: the panels are put at the layout's places at start, when the window or UI scale changes and on Reset "
      "layout, so none covers another (one you move stays until then); off: free windows";
  add("View", "Reset layout", [this] { resetLayout(); });
  sep("View");
  add(
      "View", "Top-down field", [this] { field_->setTopDown(!field_->topDown()); }, "T")
      ->checked = field_->topDown();
  add("View", "Reset 3D camera", [this] { field_->resetCamera(); });
  for (const float s : {0.75f, 1.0f, 1.25f, 1.5f, 2.0f, 2.5f, 3.0f}) {
    char label[16];
    std::snprintf(label, sizeof label, "%.0f%%", s * 100);
    add("View/UI scale", label, [this, s] { requestUiScale(s); })->checked = std::fabs(uiScale_ - s) < 0.01f;
  }
  // ---- Run
  RunJob& job = player_.job();
  add(
      "Run", "Run learning...", [this] { openRunDialog(); }, "Ctrl+R", !job.running());
  add(
      "Run", "Cancel run", [&job] { job.cancel(); }, "", job.running());
  sep("Run");
  add(
      "Run", player_.playing() ? "Pause" : "Play", [this] { player_.togglePlaying(); }, "Space");
  add(
      "Run", "Step", [this] { player_.setFrame(player_.frame() + 1); }, "Right");
  add(
      "Run", "Back", [this] { player_.setFrame(player_.frame() - 1); }, "Left");
  add(
      "Run", "Next phase", [this] { player_.stepPhase(); }, "P");
  add(
      "Run", "Next color", [this] { player_.stepColor(); }, "C");
  add(
      "Run", "First frame", [this] { player_.setFrame(0); }, "Home");
  add(
      "Run", "Last frame", [this] { player_.setFrame(timeline()->frameCount() - 1); }, "End", timeline() != nullptr);
  add(
      "Run", "Slower", [this] { player_.slower(); }, "[", player_.speed() > RunPlayer::kMinSpeed);
  add(
      "Run", "Faster", [this] { player_.faster(); }, "]", player_.speed() < RunPlayer::kMaxSpeed);
  return m;
}

bool Workbench::runMenuAction(const std::string& path, std::string* error) {
  const std::vector<MenuAction> items = menuActions();
  for (const MenuAction& a : items) {
    const std::string full = a.menu + "/" + a.label;
    const bool dots = full.size() > 3 && full.compare(full.size() - 3, 3, "...") == 0;
    if (a.label == "-" || (path != full && !(dots && path == full.substr(0, full.size() - 3)))) continue;
    if (!a.enabled || !a.run) {
      if (error) *error = "menu item '" + full + "' is disabled";
      return false;
    }
    a.run();
    return true;
  }
  if (error) *error = "no menu item '" + path + "'";
  return false;
}

std::optional<PanelRect> Workbench::menuItemRect(const std::string& path) const {
  for (const auto& [p, r] : menuRects_)
    if (p == path) return r;
  return std::nullopt;
}

void Workbench::drawMenus(const std::vector<MenuAction>& items) {
  // Each drawn header and item's rectangle replaces the one kept from an earlier frame.
  auto keepRect = [this](const std::string& path) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    const PanelRect r{a.x, a.y, b.x - a.x, b.y - a.y};
    for (auto& [p, old] : menuRects_)
      if (p == path) {
        old = r;
        return;
      }
    menuRects_.emplace_back(path, r);
  };
  // Items are grouped by menu in order; a submenu ("File/Recent files") opens inside its parent.
  std::string top, sub;
  bool topOpen = false, subOpen = false;
  auto closeSub = [&] {
    if (subOpen) ImGui::EndMenu();
    subOpen = false;
    sub.clear();
  };
  auto closeTop = [&] {
    closeSub();
    if (topOpen) ImGui::EndMenu();
    topOpen = false;
  };
  std::vector<std::string> drawnTops;
  for (const MenuAction& a : items) {
    const size_t slash = a.menu.find('/');
    const std::string t = a.menu.substr(0, slash), s = slash == std::string::npos ? "" : a.menu.substr(slash + 1);
    if (t != top) {
      closeTop();
      top = t;
      topOpen = ImGui::BeginMenu(t.c_str());
      if (!topOpen) keepRect(t);  // once open, the last item is the menu's window, not its header
    }
    if (!topOpen) continue;
    if (s != sub) {
      closeSub();
      sub = s;
      if (!s.empty()) subOpen = ImGui::BeginMenu(s.c_str());
    }
    if (!s.empty() && !subOpen) continue;
    if (a.label == "-") {
      ImGui::Separator();
      continue;
    }
    if (ImGui::MenuItem(a.label.c_str(), a.shortcut.empty() ? nullptr : a.shortcut.c_str(), a.checked.value_or(false),
                        a.enabled) &&
        a.run)
      a.run();
    keepRect(a.menu + "/" + a.label);
    if (!a.tooltip.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", a.tooltip.c_str());
  }
  closeTop();
}

}  // namespace cp::views
