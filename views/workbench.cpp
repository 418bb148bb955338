#include "workbench.hpp"

#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "panels/panels.hpp"
#include "scaffold/scaffold_timeline.hpp"
#include "util/errors.hpp"
#include "world/world_io.hpp"

namespace cp::views {

const char* panelTitle(Panel p) {
  switch (p) {
    case Panel::Field: return "Field 3D";
    case Panel::Camera: return "Camera";
    case Panel::ColorSpace: return "Color space";
    case Panel::ColorsTable: return "Colors";
    case Panel::RunControl: return "Run control";
    case Panel::WorldEditor: return "World editor";
    case Panel::Export: return "Export";
    case Panel::Count: break;
  }
  return "?";
}

std::optional<Layout> layoutFromString(const std::string& s) {
  if (s == "all") return Layout::All;
  if (s == "field") return Layout::Field;
  if (s == "camera") return Layout::Camera;
  if (s == "colorspace") return Layout::ColorSpace;
  if (s == "editor") return Layout::Editor;
  return std::nullopt;
}

Workbench::Workbench(const WorkbenchOptions& opt) : opt_(opt) {
  for (bool& v : visible_) v = opt.layout == Layout::All;
  switch (opt.layout) {
    case Layout::All: break;
    case Layout::Field: visible(Panel::Field) = true; break;
    case Layout::Camera: visible(Panel::Camera) = true; break;
    case Layout::ColorSpace: visible(Panel::ColorSpace) = true; break;
    case Layout::Editor:
      visible(Panel::WorldEditor) = true;
      visible(Panel::Field) = true;
      field_.setTopDown(true);
      break;
  }
  field_.setDragEnabled(true);
}

Workbench::~Workbench() {
  if (cameraTex_) glDeleteTextures(1, &cameraTex_);
}

// ---------------------------------------------------------------- world

void Workbench::setWorld(const World& w, const std::string& path) {
  world_ = w;
  worldPath_ = path;
  dirty_ = false;
  history_.clear();
  pendingBefore_.reset();
  selected_ = -1;
  worldChanged();
  dirty_ = false;
  field_.resetCamera();
  setTimeline(std::make_unique<ScaffoldTimeline>(world_));
}

bool Workbench::loadWorldFile(const std::string& path, std::string* error) {
  try {
    setWorld(loadWorld(path), path);
    statusMessage = "loaded " + path;
    return true;
  } catch (const std::exception& e) {
    lastError_ = e.what();
    statusMessage = lastError_;
    if (error) *error = lastError_;
    return false;
  }
}

bool Workbench::saveWorldFile(const std::string& path, std::string* error) {
  try {
    saveWorld(world_, path);
    worldPath_ = path;
    dirty_ = false;
    statusMessage = "saved " + path;
    return true;
  } catch (const std::exception& e) {
    lastError_ = e.what();
    statusMessage = lastError_;
    if (error) *error = lastError_;
    return false;
  }
}

std::vector<int> Workbench::violatingObjects() const {
  std::vector<int> out;
  for (const auto& v : violations_) {
    for (int i : {v.objectA, v.objectB})
      if (i >= 0 && std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
  }
  std::sort(out.begin(), out.end());
  return out;
}

int Workbench::objectIndex(const std::string& id) const {
  for (int i = 0; i < static_cast<int>(world_.objects.size()); ++i)
    if (world_.objects[i].id == id) return i;
  return -1;
}

void Workbench::worldChanged() {
  dirty_ = true;
  try {
    violations_ = checkConstraints(world_);
  } catch (const std::exception& e) {
    violations_.clear();
    statusMessage = std::string("constraint check failed: ") + e.what();
  }
  if (selected_ >= static_cast<int>(world_.objects.size())) selected_ = -1;
  field_.setWorld(world_);
}

void Workbench::edit(const std::string& what, const std::function<void(World&)>& f) {
  history_.push(world_, what);
  f(world_);
  worldChanged();
}

void Workbench::trackItemEdit(const char* what) {
  if (ImGui::IsItemActivated()) pendingBefore_ = world_;
  if (ImGui::IsItemDeactivatedAfterEdit() && pendingBefore_) {
    history_.push(*pendingBefore_, what);
    pendingBefore_.reset();
  } else if (ImGui::IsItemDeactivated()) {
    pendingBefore_.reset();
  }
}

bool Workbench::moveObject(const std::string& id, double dx, double dy) {
  const int i = objectIndex(id);
  if (i < 0) return false;
  edit("move " + id, [&](World& w) {
    w.objects[i].pose.x += dx;
    w.objects[i].pose.y += dy;
  });
  selected_ = i;
  return true;
}

bool Workbench::undo() {
  if (!history_.undo(world_)) return false;
  worldChanged();
  return true;
}

bool Workbench::redo() {
  if (!history_.redo(world_)) return false;
  worldChanged();
  return true;
}

// ---------------------------------------------------------------- run

void Workbench::setTimeline(std::unique_ptr<RunTimeline> t) {
  timeline_ = std::move(t);
  frame_ = -1;
  setFrame(0);
}

void Workbench::setFrame(int f) {
  if (!timeline_) return;
  f = std::clamp(f, 0, std::max(timeline_->frameCount() - 1, 0));
  if (f == frame_) return;
  frame_ = f;
  state_ = timeline_->state(f);
  cameraDirty_ = true;
  colorSpace_.setGaussians(state_.gaussians);
  std::vector<Rgb> palette;
  for (const auto& g : state_.gaussians) palette.push_back(g.rgb);
  colorSpace_.setSamples(state_.samples, palette);
}

void Workbench::advance(double dt) {
  if (!playing_ || !timeline_) return;
  playAccum_ += dt * timeline_->fps();
  const int steps = static_cast<int>(playAccum_);
  playAccum_ -= steps;
  if (steps > 0) {
    const int last = timeline_->frameCount() - 1;
    if (frame_ >= last) {
      playing_ = false;
      return;
    }
    setFrame(std::min(frame_ + steps, last));
  }
}

void Workbench::syncFieldOverlay() {
  FieldOverlay o = state_.field;
  o.highlighted = violatingObjects();
  o.selected = selected_;
  field_.setOverlay(o);
}

// ---------------------------------------------------------------- camera texture

unsigned int Workbench::cameraTexture() {
  const cv::Mat& img = state_.camera.ycbcr;
  if (img.empty() || img.type() != CV_8UC3) return 0;
  if (!cameraDirty_ && cameraTex_) return cameraTex_;
  cameraDirty_ = false;
  const CameraOverlayOptions& ov = cameraOverlay_;
  const auto& pal = state_.camera.labelPalette;
  std::vector<uint8_t> rgba(static_cast<size_t>(img.cols) * img.rows * 4);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      Rgb c = ycbcrToRgb({p[0], p[1], p[2]});
      auto blend = [&](const cv::Mat& labels, float alpha) {
        if (labels.empty() || labels.size() != img.size()) return;
        const int l = labels.at<uint8_t>(y, x);
        if (l <= 0 || l >= static_cast<int>(pal.size())) return;
        for (int k = 0; k < 3; ++k) c[k] = static_cast<uint8_t>(std::lround(c[k] * (1 - alpha) + pal[l][k] * alpha));
      };
      if (ov.groundTruth) blend(state_.camera.groundTruth, 1.0f);
      if (ov.segmentation) blend(state_.camera.segmentation, ov.segmentationAlpha);
      uint8_t* d = &rgba[(static_cast<size_t>(y) * img.cols + x) * 4];
      d[0] = c[0];
      d[1] = c[1];
      d[2] = c[2];
      d[3] = 255;
    }
  if (!cameraTex_) glGenTextures(1, &cameraTex_);
  glBindTexture(GL_TEXTURE_2D, cameraTex_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, img.cols, img.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  cameraTexW_ = img.cols;
  cameraTexH_ = img.rows;
  return cameraTex_;
}

// ---------------------------------------------------------------- frame

void Workbench::requestQuit() {
  if (!dirty_) {
    quitConfirmed_ = true;
    return;
  }
  pending_ = Pending::Quit;
  openPrompt_ = true;
}

void Workbench::requestOpen(const std::string& path) {
  if (!dirty_) {
    loadWorldFile(path);
    return;
  }
  pending_ = Pending::Open;
  pendingPath_ = path;
  openPrompt_ = true;
}

void Workbench::layoutPanel(Panel p, float x, float y, float w, float h) {
  rects_[static_cast<int>(p)] = {std::floor(x), std::floor(y), std::floor(w), std::floor(h)};
}

void Workbench::applyLayout(Panel p) {
  const auto& r = rects_[static_cast<int>(p)];
  const ImGuiCond cond = opt_.fixedLayout ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  ImGui::SetNextWindowPos(ImVec2(r[0], r[1]), cond);
  ImGui::SetNextWindowSize(ImVec2(r[2], r[3]), cond);
}

void Workbench::handleShortcuts() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  // Key indices: named ImGuiKey_ entries where ImGui 1.86 has them; 'S', 'T' and ' '
  // are GLFW key codes (ASCII), which is what the GLFW backend stores in KeysDown.
  if (io.KeyCtrl && ImGui::IsKeyPressed('S', false)) {
    if (!worldPath_.empty()) saveWorldFile(worldPath_);
  }
  if (io.KeyCtrl && !io.KeyShift && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false)) undo();
  if (io.KeyCtrl && (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y), false) ||
                     (io.KeyShift && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false))))
    redo();
  if (!io.KeyCtrl && ImGui::IsKeyPressed(' ', false)) playing_ = !playing_;
  if (!io.KeyCtrl && ImGui::IsKeyPressed('T', false)) field_.setTopDown(!field_.topDown());
}

void Workbench::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open world...")) {
      openDialog_ = true;
      std::snprintf(pathBuf_, sizeof pathBuf_, "%s", worldPath_.c_str());
    }
    if (ImGui::MenuItem("Save", "Ctrl+S", false, !worldPath_.empty())) saveWorldFile(worldPath_);
    if (ImGui::MenuItem("Save as...")) {
      saveAsDialog_ = true;
      std::snprintf(pathBuf_, sizeof pathBuf_, "%s", worldPath_.c_str());
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string u = "Undo " + history_.undoLabel(), r = "Redo " + history_.redoLabel();
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, history_.canUndo())) undo();
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Y", false, history_.canRedo())) redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    for (int i = 0; i < static_cast<int>(Panel::Count); ++i)
      ImGui::MenuItem(panelTitle(static_cast<Panel>(i)), nullptr, &visible_[i]);
    ImGui::Separator();
    bool td = field_.topDown();
    if (ImGui::MenuItem("Top-down field", "T", &td)) field_.setTopDown(td);
    if (ImGui::MenuItem("Reset 3D camera")) field_.resetCamera();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Run")) {
    if (ImGui::MenuItem(playing_ ? "Pause" : "Play", "Space")) playing_ = !playing_;
    if (ImGui::MenuItem("Step", "Right")) setFrame(frame_ + 1);
    if (ImGui::MenuItem("Back", "Left")) setFrame(frame_ - 1);
    if (ImGui::MenuItem("Restart")) setFrame(0);
    ImGui::EndMenu();
  }
  ImGui::SameLine(ImGui::GetWindowWidth() * 0.45f);
  ImGui::TextDisabled("%s%s", world_.name.c_str(), dirty_ ? " (unsaved)" : "");
  ImGui::EndMainMenuBar();
}

void Workbench::drawModals() {
  if (openPrompt_) {
    ImGui::OpenPopup("Unsaved changes");
    openPrompt_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The world \"%s\" has unsaved changes.", world_.name.c_str());
    auto proceed = [&]() {
      if (pending_ == Pending::Quit) quitConfirmed_ = true;
      if (pending_ == Pending::Open) loadWorldFile(pendingPath_);
      pending_ = Pending::None;
      ImGui::CloseCurrentPopup();
    };
    if (ImGui::Button("Save") && !worldPath_.empty() && saveWorldFile(worldPath_)) proceed();
    ImGui::SameLine();
    if (ImGui::Button("Discard")) proceed();
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      pending_ = Pending::None;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  for (int dlg = 0; dlg < 2; ++dlg) {
    bool& flag = dlg == 0 ? openDialog_ : saveAsDialog_;
    const char* title = dlg == 0 ? "Open world" : "Save world as";
    if (flag) {
      ImGui::OpenPopup(title);
      flag = false;
    }
    if (ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::SetNextItemWidth(480);
      ImGui::InputText("path", pathBuf_, sizeof pathBuf_);
      if (ImGui::Button("OK")) {
        if (dlg == 0)
          requestOpen(pathBuf_);
        else
          saveWorldFile(pathBuf_);
        ImGui::CloseCurrentPopup();
      }
      ImGui::SameLine();
      if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
    }
  }
}

void Workbench::placePanels() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  // Not WorkPos/WorkSize: on the very first frame they do not account for the menu
  // bar yet, and a first-use layout would be saved under it.
  const float mb = opt_.menuBar ? ImGui::GetFrameHeight() : 0.0f;
  const float W = vp->Size.x, H = vp->Size.y - mb, X = vp->Pos.x, Y = vp->Pos.y + mb;
  switch (opt_.layout) {
    case Layout::All: {
      const float lw = W * 0.24f, cw = W * 0.48f, rw = W - lw - cw;
      layoutPanel(Panel::WorldEditor, X, Y, lw, H * 0.62f);
      layoutPanel(Panel::ColorsTable, X, Y + H * 0.62f, lw, H * 0.38f);
      layoutPanel(Panel::Field, X + lw, Y, cw, H * 0.72f);
      layoutPanel(Panel::RunControl, X + lw, Y + H * 0.72f, cw, H * 0.28f);
      layoutPanel(Panel::Camera, X + lw + cw, Y, rw, H * 0.40f);
      layoutPanel(Panel::ColorSpace, X + lw + cw, Y + H * 0.40f, rw, H * 0.45f);
      layoutPanel(Panel::Export, X + lw + cw, Y + H * 0.85f, rw, H * 0.15f);
      break;
    }
    case Layout::Field: layoutPanel(Panel::Field, X, Y, W, H); break;
    case Layout::Camera: layoutPanel(Panel::Camera, X, Y, W, H); break;
    case Layout::ColorSpace: layoutPanel(Panel::ColorSpace, X, Y, W, H); break;
    case Layout::Editor:
      layoutPanel(Panel::WorldEditor, X, Y, W * 0.36f, H);
      layoutPanel(Panel::Field, X + W * 0.36f, Y, W * 0.64f, H);
      break;
  }
}

void Workbench::drawFrame() {
  handleShortcuts();
  if (opt_.menuBar) drawMenuBar();
  syncFieldOverlay();
  placePanels();
  // Draw order fixed so overlapping/focus never depends on history.
  struct Entry {
    Panel p;
    void (*draw)(Workbench&);
  };
  const Entry panels[] = {{Panel::WorldEditor, drawWorldEditorPanel}, {Panel::ColorsTable, drawColorsTablePanel},
                          {Panel::Field, drawFieldPanel},             {Panel::RunControl, drawRunControlPanel},
                          {Panel::Camera, drawCameraPanel},           {Panel::ColorSpace, drawColorSpacePanel},
                          {Panel::Export, drawExportPanel}};
  for (const Entry& e : panels) {
    if (!visible(e.p)) continue;
    applyLayout(e.p);
    e.draw(*this);
  }
  drawModals();
}

}  // namespace cp::views
