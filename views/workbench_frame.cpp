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
  if (!doc_.dirty()) {
    quitConfirmed_ = true;
    return;
  }
  pending_ = Pending::Quit;
  openPrompt_ = true;
}

void Workbench::requestOpen(const std::string& path) {
  if (!doc_.dirty()) {
    loadWorldFile(path);
    return;
  }
  pending_ = Pending::Open;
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
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open world...")) {
      openDialog_ = true;
      std::snprintf(pathBuf_, sizeof pathBuf_, "%s", doc_.path().c_str());
    }
    // The image's path box is in the Camera panel, next to the inspector that uses it.
    if (ImGui::MenuItem("Open image...")) visible(Panel::Camera) = showOpenImage = true;
    if (ImGui::MenuItem("Save", "Ctrl+S", false, !doc_.path().empty())) saveWorldFile(doc_.path());
    if (ImGui::MenuItem("Save as...")) {
      saveAsDialog_ = true;
      std::snprintf(pathBuf_, sizeof pathBuf_, "%s", doc_.path().c_str());
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    // World edits and map corrections share one history (WorldDocument::undo).
    const std::string u = "Undo " + doc_.undoLabel(), r = "Redo " + doc_.redoLabel();
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, doc_.canUndo())) doc_.undo();
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Y", false, doc_.canRedo())) doc_.redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    for (const PanelSpec& s : panelTable()) ImGui::MenuItem(s.title, nullptr, &visible(s.panel));
    ImGui::Separator();
    bool td = field_->topDown();
    if (ImGui::MenuItem("Top-down field", "T", &td)) field_->setTopDown(td);
    if (ImGui::MenuItem("Reset 3D camera")) field_->resetCamera();
    if (ImGui::BeginMenu("UI scale")) {
      for (const float s : {0.75f, 1.0f, 1.25f, 1.5f, 2.0f, 2.5f, 3.0f}) {
        char label[16];
        std::snprintf(label, sizeof label, "%.0f%%", s * 100);
        if (ImGui::MenuItem(label, nullptr, std::fabs(uiScale_ - s) < 0.01f)) requestUiScale(s);
      }
      ImGui::EndMenu();
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Run")) {
    RunJob& job = player_.job();
    if (ImGui::MenuItem("Run learning...", "Ctrl+R", false, !job.running())) openRunDialog();
    if (ImGui::MenuItem("Cancel run", nullptr, false, job.running())) job.cancel();
    ImGui::Separator();
    if (ImGui::MenuItem(player_.playing() ? "Pause" : "Play", "Space")) player_.togglePlaying();
    if (ImGui::MenuItem("Step", "Right")) player_.setFrame(player_.frame() + 1);
    if (ImGui::MenuItem("Back", "Left")) player_.setFrame(player_.frame() - 1);
    if (ImGui::MenuItem("Next phase", "P")) player_.stepPhase();
    if (ImGui::MenuItem("Next color", "C")) player_.stepColor();
    if (ImGui::MenuItem("First frame", "Home")) player_.setFrame(0);
    if (ImGui::MenuItem("Last frame", "End", false, timeline() != nullptr))
      player_.setFrame(timeline()->frameCount() - 1);
    if (ImGui::MenuItem("Slower", "[", false, player_.speed() > RunPlayer::kMinSpeed)) player_.slower();
    if (ImGui::MenuItem("Faster", "]", false, player_.speed() < RunPlayer::kMaxSpeed)) player_.faster();
    ImGui::EndMenu();
  }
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
  if (proceed && pending_ == Pending::Open) loadWorldFile(pendingPath_);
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
    ImGui::Text("The world \"%s\" has unsaved changes.", doc_.world().name.c_str());
    auto answer = [&](bool proceed) {
      ImGui::CloseCurrentPopup();
      resolvePending(proceed);
    };
    if (modalButton("Save") && !doc_.path().empty() && saveWorldFile(doc_.path())) answer(true);
    ImGui::SameLine();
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
  for (int dlg = 0; dlg < 2; ++dlg) {
    bool& flag = dlg == 0 ? openDialog_ : saveAsDialog_;
    const char* title = dlg == 0 ? "Open world" : "Save world as";
    if (flag) {
      ImGui::OpenPopup(title);
      flag = false;
    }
    if (begin(title)) {
      ImGui::SetNextItemWidth(480);
      ImGui::InputText("path", pathBuf_, sizeof pathBuf_);
      if (modalButton("OK")) {
        if (dlg == 0)
          requestOpen(pathBuf_);
        else
          saveWorldFile(pathBuf_);
        ImGui::CloseCurrentPopup();
      }
      ImGui::SameLine();
      if (modalButton("Cancel")) ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
    }
  }
  modalAnswer_.clear();  // a label no button of the open modal has is dropped, not kept for a later one
}

void Workbench::placePanels() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  // Not WorkPos/WorkSize: on the very first frame they do not account for the menu
  // bar yet, and a first-use layout would be saved under it.
  const float mb = opt_.menuBar ? ImGui::GetFrameHeight() : 0.0f;
  const float W = vp->Size.x, H = vp->Size.y - mb, X = vp->Pos.x, Y = vp->Pos.y + mb;
  for (const PanelSpec& s : panelTable()) {
    const PanelRect& f =
        opt_.rects ? (*opt_.rects)[static_cast<size_t>(s.panel)] : s.rects[static_cast<size_t>(opt_.layout)];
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
  const ImGuiCond cond = opt_.fixedLayout ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  for (const PanelSpec& s : panelTable()) {
    if (!visible(s.panel)) continue;
    const PanelRect& r = rects_[static_cast<int>(s.panel)];
    ImGui::SetNextWindowPos(ImVec2(r.x, r.y), cond);
    ImGui::SetNextWindowSize(ImVec2(r.w, r.h), cond);
    s.draw(*this);
  }
  drawModals();
  locateScreenshotPanel();
}

}  // namespace cp::views
