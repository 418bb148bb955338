// The Workbench's ImGui frame: shortcuts, the menu bar, the panels of the panel
// table placed by their default rectangles, and the modal dialogs.
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "chromaplan/views/vtk/field3d_view.hpp"
#include "chromaplan/views/workbench.hpp"

namespace cp::views {

void Workbench::requestQuit() {
  if (!doc_.dirty() && !correctionsUnexported()) {
    quitConfirmed_ = true;
    return;
  }
  pending_ = Pending::Quit;
  openPrompt_ = true;
}

void Workbench::requestOpenFile(RecentFile::Kind kind, const std::string& path) {
  // A world or a log replaces the world: ask first if it has unsaved edits.
  const bool replacesWorld = kind == RecentFile::Kind::World || kind == RecentFile::Kind::RunLog;
  if (!replacesWorld || !doc_.dirty()) {
    openFile(kind, path);
    return;
  }
  pending_ = Pending::Open;
  pendingKind_ = kind;
  pendingPath_ = path;
  openPrompt_ = true;
}

void Workbench::handleShortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  // Escape closes an open menu or popup (keyboard navigation did that; modals stay, as before).
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) ImGui::ClosePopupsExceptModals();
  // The keyboard belongs to whatever has it: a text field, an active widget (a drag in
  // progress), a modal dialog or an open menu. ImGui's keyboard navigation is off
  // (imgui_session.cpp), so io.WantCaptureKeyboard means exactly the first three here.
  if (io.WantTextInput || io.WantCaptureKeyboard || ImGui::IsAnyItemActive() ||
      ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel))
    return;
  // Key indices: named ImGuiKey_ entries where ImGui 1.86 has them; 'S', 'T', 'Q' and ' '
  // are GLFW key codes (ASCII), which is what the GLFW backend stores in KeysDown.
  if (io.KeyCtrl && ImGui::IsKeyPressed('Q', false)) requestQuit();
  if (io.KeyCtrl && ImGui::IsKeyPressed('S', false)) {
    if (!doc_.path().empty()) saveWorldFile(doc_.path());
  }
  if (io.KeyCtrl && !io.KeyShift && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false)) doc_.undo();
  if (io.KeyCtrl && (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y), false) ||
                     (io.KeyShift && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false))))
    doc_.redo();
  if (!io.KeyCtrl && ImGui::IsKeyPressed(' ', false)) player_.togglePlaying();
  if (!io.KeyCtrl && ImGui::IsKeyPressed('T', false)) field_->setTopDown(!field_->topDown());
  if (!io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow)))
    player_.setFrame(player_.frame() + 1);
  if (!io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) player_.setFrame(player_.frame() - 1);
  if (!io.KeyCtrl && ImGui::IsKeyPressed('P', false)) player_.stepPhase();
  if (!io.KeyCtrl && ImGui::IsKeyPressed('C', false)) player_.stepColor();
  // Run and timeline (issue 11 item 3): first / last frame, playback speed ('[' and ']' are GLFW codes).
  if (!io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home), false)) player_.setFrame(0);
  if (!io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_End), false) && timeline())
    player_.setFrame(timeline()->frameCount() - 1);
  if (!io.KeyCtrl && ImGui::IsKeyPressed('[', false)) player_.slower();
  if (!io.KeyCtrl && ImGui::IsKeyPressed(']', false)) player_.faster();
  if (io.KeyCtrl && ImGui::IsKeyPressed('R', false)) openRunDialog();
}

void Workbench::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  drawMenus(menuActions());
  ImGui::SameLine(ImGui::GetWindowWidth() * 0.45f);
  ImGui::TextDisabled("%s%s%s", doc_.world().name.c_str(), doc_.dirty() ? " (unsaved)" : "",
                      runStale() ? " (run stale)" : "");
  ImGui::EndMainMenuBar();
}

void Workbench::drawRunDialog() {
  if (runDialog_) {
    ImGui::OpenPopup("Run learning");
    runDialog_ = false;
  }
  if (!ImGui::BeginPopupModal("Run learning", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  shownModal_ = "Run learning";
  LiveRunRequest& req = player_.request();
  int seed = static_cast<int>(req.seed);
  ImGui::SetNextItemWidth(160);
  if (ImGui::InputInt("seed", &seed)) req.seed = static_cast<uint64_t>(std::max(0, seed));
  const char* cur = req.illumination.empty() ? "(world default)" : req.illumination.c_str();
  ImGui::SetNextItemWidth(220);
  if (ImGui::BeginCombo("illumination", cur)) {
    if (ImGui::Selectable("(world default)", req.illumination.empty())) req.illumination.clear();
    for (const auto& il : doc_.world().illuminations)
      if (ImGui::Selectable(il.name.c_str(), req.illumination == il.name)) req.illumination = il.name;
    ImGui::EndCombo();
  }
  ImGui::Checkbox("recovery (beyond the paper)", &req.recovery);
  ImGui::Checkbox("unknown start (the planner is not told the start pose)", &req.unknownStart);
  ImGui::SetNextItemWidth(320);
  ImGui::InputText("run log (optional)", runLogBuf_, sizeof runLogBuf_);
  if (!doc_.violations().empty())
    ImGui::TextColored(ImVec4(1, 0.5f, 0.3f, 1), "the world violates %zu constraint(s)", doc_.violations().size());
  if (modalButton("Start")) {
    LiveRunRequest r = req;
    r.logPath = runLogBuf_;
    startLearningRun(r);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (modalButton("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

bool Workbench::modalButton(const char* label) {
  const bool clicked = ImGui::Button(label);
  if (modalAnswer_ != label) return clicked;
  modalAnswer_.clear();
  return true;
}

void Workbench::resolvePending(bool proceed) {
  if (proceed && pending_ == Pending::Quit) quitConfirmed_ = true;
  if (proceed && pending_ == Pending::Open) openFile(pendingKind_, pendingPath_);
  pending_ = Pending::None;
}

std::optional<float> Workbench::takeUiScaleRequest() {
  auto r = uiScaleRequest_;
  uiScaleRequest_.reset();
  return r;
}

void Workbench::drawModals() {
  shownModal_.clear();
  // Each BeginPopupModal that is open notes its title for shownModal().
  auto begin = [&](const char* title) {
    if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return false;
    shownModal_ = title;
    return true;
  };
  drawRunDialog();
  if (overwritePrompt_) {
    ImGui::OpenPopup("Overwrite?");
    overwritePrompt_ = false;
  }
  if (begin("Overwrite?")) {
    ImGui::TextUnformatted(overwriteWhat_.c_str());
    if (modalButton("Overwrite")) {
      if (overwriteAction_) overwriteAction_();
      overwriteAction_ = nullptr;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (modalButton("Cancel")) {
      overwriteAction_ = nullptr;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (openPrompt_) {
    ImGui::OpenPopup("Unsaved changes");
    openPrompt_ = false;
  }
  if (begin("Unsaved changes")) {
    if (doc_.dirty()) ImGui::Text("The world \"%s\" has unsaved changes.", doc_.world().name.c_str());
    if (pending_ == Pending::Quit && correctionsUnexported())
      ImGui::Text("%zu map corrections are not exported (Export > Color maps writes them).",
                  doc_.mapEditor().corrections().size());
    auto answer = [&](bool proceed) {
      ImGui::CloseCurrentPopup();
      resolvePending(proceed);
    };
    if (doc_.dirty()) {  // only corrections to lose: nothing to save here (Export writes them)
      if (modalButton("Save") && !doc_.path().empty() && saveWorldFile(doc_.path())) answer(true);
      ImGui::SameLine();
    }
    if (modalButton("Discard")) answer(true);
    ImGui::SameLine();
    if (modalButton("Cancel")) answer(false);
    ImGui::EndPopup();
  }
  if (errorPrompt_) {
    ImGui::OpenPopup("Error");
    errorPrompt_ = false;
  }
  if (begin("Error")) {
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40);
    ImGui::TextUnformatted(errorText_.c_str());
    ImGui::PopTextWrapPos();
    if (modalButton("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (const auto chosen = fileDialog_.draw([this](const char* label) { return modalButton(label); })) {
    if (dialogSave_)
      saveWorldFile(*chosen);
    else
      requestOpenFile(dialogKind_, *chosen);
  }
  if (fileDialog_.shown()) shownModal_ = fileDialog_.title();
  modalAnswer_.clear();  // a label no button of the open modal has is dropped, not kept for a later one
}

void Workbench::setTiled(bool on) {
  tiled_ = on;
  tiledRects_.reset();  // tiling turned on places the panels at once
  settingsChanged();
}

void Workbench::resetLayout() {
  const PanelRects start = opt_.rects ? *opt_.rects : tableLayout(opt_.layout);
  for (const PanelSpec& s : panelTable()) visible(s.panel) = start[static_cast<size_t>(s.panel)].shown();
  resetLayout_ = true;
  setTiled(true);
  statusMessage = "layout reset";
}

void Workbench::placePanels() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  // Not WorkPos/WorkSize: on the very first frame they do not account for the menu
  // bar yet, and a first-use layout would be saved under it.
  const float mb = opt_.menuBar ? ImGui::GetFrameHeight() : 0.0f;
  const float W = vp->Size.x, H = vp->Size.y - mb, X = vp->Pos.x, Y = vp->Pos.y + mb;
  const std::optional<PanelRects>& custom = noWorldRects_ ? noWorldRects_ : opt_.rects;
  for (const PanelSpec& s : panelTable()) {
    const PanelRect& f = custom ? (*custom)[static_cast<size_t>(s.panel)] : s.rects[static_cast<size_t>(opt_.layout)];
    if (f.shown())
      rects_[static_cast<int>(s.panel)] = {std::floor(X + W * f.x), std::floor(Y + H * f.y), std::floor(W * f.w),
                                           std::floor(H * f.h)};
  }
}

void Workbench::locateScreenshotPanel() {
  if (!screenshot_ || !screenshotPanel_) return;
  if (ImGuiWindow* w = ImGui::FindWindowByName(panelTitle(*screenshotPanel_))) {
    const float s = ImGui::GetIO().DisplayFramebufferScale.x;
    screenshot_->x = static_cast<int>(w->Pos.x * s);
    screenshot_->y = static_cast<int>(w->Pos.y * s);
    screenshot_->w = static_cast<int>(w->Size.x * s);
    screenshot_->h = static_cast<int>(w->Size.y * s);
  }
  screenshotPanel_.reset();
}

void Workbench::drawFrame() {
  pollJob();
  takeStreamFrame();
  handleShortcuts();
  if (opt_.menuBar) drawMenuBar();
  syncFieldOverlay();
  placePanels();
  // Tiled (the default): the panels are put at the layout's places at start, whenever those
  // change (a resized window, another UI scale) and on Reset layout or Tile panels, so none
  // buries another; in between a panel the user moves stays where it is put (placing it every
  // frame overrode every move and imgui.ini). Free windows: placed once, or again after Reset
  // layout. Snapshots: every frame.
  auto sameRects = [](const auto& a, const auto& b) {
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].w != b[i].w || a[i].h != b[i].h) return false;
    return true;
  };
  const bool retile = tiled_ && (resetLayout_ || !tiledRects_ || !sameRects(*tiledRects_, rects_));
  const ImGuiCond cond = opt_.fixedLayout || retile || resetLayout_ ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  if (tiled_) tiledRects_ = rects_;
  resetLayout_ = false;
  for (const PanelSpec& s : panelTable()) {
    if (!visible(s.panel)) continue;
    const PanelRect& r = rects_[static_cast<int>(s.panel)];
    if (r.shown()) {
      ImGui::SetNextWindowPos(ImVec2(r.x, r.y), cond);
      ImGui::SetNextWindowSize(ImVec2(r.w, r.h), cond);
    } else {  // not in the layout (shown from the View menu): a free window
      ImGui::SetNextWindowSize(ImVec2(ImGui::GetFontSize() * 30, ImGui::GetFontSize() * 20), ImGuiCond_FirstUseEver);
    }
    s.draw(*this);
  }
  drawModals();
  locateScreenshotPanel();
}

}  // namespace cp::views
