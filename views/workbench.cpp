#include "chromaplan/views/workbench.hpp"

#include <GL/gl.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/stats_json.hpp"
#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/run/run_outputs.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/world/world_io.hpp"

namespace cp::views {

const char* panelTitle(Panel p) {
  switch (p) {
    case Panel::Field:
      return "Field 3D";
    case Panel::Camera:
      return "Camera";
    case Panel::ColorSpace:
      return "Color space";
    case Panel::ColorsTable:
      return "Colors";
    case Panel::RunControl:
      return "Run control";
    case Panel::WorldEditor:
      return "World editor";
    case Panel::Export:
      return "Export";
    case Panel::Count:
      break;
  }
  return "?";
}

std::optional<Layout> layoutFromString(const std::string& s) {
  if (s == "all") return Layout::All;
  if (s == "field") return Layout::Field;
  if (s == "camera") return Layout::Camera;
  if (s == "colorspace") return Layout::ColorSpace;
  if (s == "editor") return Layout::Editor;
  if (s == "run") return Layout::Run;
  if (s == "export") return Layout::Export;
  return std::nullopt;
}

Workbench::Workbench(const WorkbenchOptions& opt) : opt_(opt) {
  for (bool& v : visible_) v = opt.layout == Layout::All;
  switch (opt.layout) {
    case Layout::All:
      break;
    case Layout::Field:
      visible(Panel::Field) = true;
      break;
    case Layout::Camera:
      visible(Panel::Camera) = true;
      break;
    case Layout::ColorSpace:
      visible(Panel::ColorSpace) = true;
      break;
    case Layout::Run:
      visible(Panel::Field) = true;
      visible(Panel::Camera) = true;
      visible(Panel::RunControl) = true;
      break;
    case Layout::Export:
      visible(Panel::ColorsTable) = true;
      visible(Panel::Export) = true;
      break;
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
  if (sliceTex_) glDeleteTextures(1, &sliceTex_);
}

// ---------------------------------------------------------------- world

void Workbench::setWorld(const World& w, const std::string& path) {
  world_ = w;
  worldPath_ = path;
  dirty_ = false;
  history_.clear();
  pendingBefore_.reset();
  selected_ = -1;
  selectedColor_ = -1;
  worldChanged();
  dirty_ = false;
  field_.resetCamera();
  // A run belongs to the world it was recorded in: loading another world drops it.
  job_.cancel();
  job_.wait();
  job_.take();
  timeline_.reset();
  frame_ = 0;
  playing_ = false;
  state_ = RunState();
  applyState();
}

bool Workbench::loadWorldFile(const std::string& path, std::string* error) {
  try {
    setWorld(loadWorld(path), path);
    statusMessage = "loaded " + path;
    if (autoRun_) startLearningRun(runReq_);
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

bool Workbench::startLearningRun(const LiveRunRequest& req) {
  if (job_.running()) return false;
  runReq_ = req;
  playing_ = false;
  const bool ok = job_.startLive(world_, req);
  if (ok) statusMessage = "learning run started (seed " + std::to_string(req.seed) + ")";
  return ok;
}

bool Workbench::startReplay(const std::string& logPath) {
  if (job_.running()) return false;
  playing_ = false;
  const bool ok = job_.startReplay(world_, logPath);
  if (ok) statusMessage = "replaying " + logPath;
  return ok;
}

bool Workbench::pollJob() {
  if (!job_.finished()) return false;
  const std::string err = job_.error();
  auto run = job_.take();
  if (!run) {
    statusMessage = err.empty() ? "run cancelled" : "run failed: " + err;
    lastError_ = statusMessage;
    return false;
  }
  statusMessage = run->describe();
  setTimeline(std::move(run));
  return true;
}

void Workbench::stepPhase() {
  if (!timeline_) return;
  const int f = timeline_->nextPhaseFrame(frame_);
  setFrame(f >= 0 ? f : timeline_->frameCount() - 1);
}

void Workbench::stepColor() {
  if (!timeline_) return;
  const int f = timeline_->nextColorFrame(frame_);
  setFrame(f >= 0 ? f : timeline_->frameCount() - 1);
}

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
  applyState();
}

void Workbench::applyState() {
  cameraDirty_ = true;
  // Samples and ellipsoids index state_.gaussians: find the selected color there by name.
  int highlight = -1;
  if (selectedColor_ >= 0 && selectedColor_ < static_cast<int>(world_.colors.size()))
    for (size_t i = 0; i < state_.gaussians.size(); ++i)
      if (state_.gaussians[i].name == world_.colors[selectedColor_].name) highlight = static_cast<int>(i);
  // -2: a color is selected but has no Gaussian (not scheduled): every sample is dimmed.
  colorSpace_.setHighlight(selectedColor_ < 0 ? -1 : (highlight >= 0 ? highlight : -2));
  colorSpace_.setGaussians(state_.gaussians);
  std::vector<Rgb> palette;
  for (const auto& g : state_.gaussians) palette.push_back(g.rgb);
  colorSpace_.setSamples(state_.samples, palette);
}

void Workbench::selectColor(int colorIndex) {
  if (colorIndex < 0 || colorIndex >= static_cast<int>(world_.colors.size())) colorIndex = -1;
  if (colorIndex == selectedColor_) return;
  selectedColor_ = colorIndex;
  applyState();
}

int Workbench::colorIndex(const std::string& name) const {
  for (size_t i = 0; i < world_.colors.size(); ++i)
    if (world_.colors[i].name == name) return static_cast<int>(i);
  return -1;
}

std::shared_ptr<const color::ColorModelSet> Workbench::currentModels() const {
  if (stream_ && loadedMap_) return std::shared_ptr<const color::ColorModelSet>(loadedMap_, &loadedMap_->set);
  if (timeline_) return timeline_->modelsAt(frame_);
  if (loadedMap_) return std::shared_ptr<const color::ColorModelSet>(loadedMap_, &loadedMap_->set);
  return nullptr;
}

void Workbench::setCameraStream(std::unique_ptr<CameraStream> s) {
  stream_ = std::move(s);
  if (stream_) {
    visible(Panel::Camera) = true;
    statusMessage = "camera stream: " + stream_->describe();
  }
}

// ---------------------------------------------------------------- export

namespace {
const char* const kExportFiles[] = {"colormap.cpmap", "colormap.col", "colors.txt", "colormap_atlas.png",
                                    "colors.json"};
}

std::vector<std::string> Workbench::existingExportFiles(const std::string& dir) const {
  std::vector<std::string> out;
  std::error_code ec;
  for (const char* f : kExportFiles) {
    const auto p = std::filesystem::path(dir) / f;
    if (std::filesystem::exists(p, ec)) out.push_back(p.string());
  }
  return out;
}

bool Workbench::exportColorMaps(const std::string& dir, std::string* message) {
  try {
    color::MapBundle bundle;
    if (stream_ && loadedMap_) {
      bundle = *loadedMap_;
    } else {
      auto set = currentModels();
      if (!set) throw InputError("nothing to export: no run or color map loaded");
      bundle = color::bundleFromSet(*set);
    }
    ensureDirectory(dir);
    std::vector<std::string> notes;
    const auto written = writeColorMapExports(dir, bundle, &notes);
    std::string m = "wrote " + std::to_string(written.size()) + " files to " + dir;
    if (timeline_ && !stream_) m += " (models at t " + std::to_string(state_.time).substr(0, 5) + " s)";
    for (const auto& n : notes) m += "; " + n;
    statusMessage = m;
    if (message) *message = m;
    return true;
  } catch (const std::exception& e) {
    statusMessage = std::string("export failed: ") + e.what();
    if (message) *message = statusMessage;
    return false;
  }
}

bool Workbench::exportStatsJson(const std::string& path, std::string* message) {
  try {
    auto set = currentModels();
    if (!set) throw InputError("nothing to export: no run or color map loaded");
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) ensureDirectory(parent.string());
    writeFileAtomic(path, color::statsToJson(*set).dump(2) + "\n");
    statusMessage = "wrote " + path;
    if (message) *message = statusMessage;
    return true;
  } catch (const std::exception& e) {
    statusMessage = std::string("export failed: ") + e.what();
    if (message) *message = statusMessage;
    return false;
  }
}

void Workbench::requestScreenshot(const std::string& path, std::optional<Panel> panel) {
  screenshot_ = ScreenshotRequest{path};
  screenshotPanel_ = panel;
}

std::optional<ScreenshotRequest> Workbench::takeScreenshotRequest() {
  auto r = std::move(screenshot_);
  screenshot_.reset();
  return r;
}

void Workbench::promptOverwrite(const std::string& what, std::function<void()> action) {
  overwriteWhat_ = what;
  overwriteAction_ = std::move(action);
  overwritePrompt_ = true;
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
  o.selectedColor = selectedColor_;
  field_.setOverlay(o);
}

// ---------------------------------------------------------------- camera texture

unsigned int Workbench::cameraTexture() {
  const cv::Mat& img = state_.camera.ycbcr;
  if (img.empty() || img.type() != CV_8UC3) return 0;
  if (!cameraDirty_ && cameraTex_) return cameraTex_;
  cameraDirty_ = false;
  const CameraOverlayOptions& ov = cameraOverlay_;
  const CameraFrameView& cam = state_.camera;
  // Core conversions: YCbCr -> BGR, label images through the run's models (display colors).
  cv::Mat bgr = color::ycbcrToBgr(img);
  const auto set = currentModels();
  if (set) {
    // A selected color: only its label (value = World::colors index + 1) is drawn.
    auto only = [&](const cv::Mat& labels) {
      if (selectedColor_ < 0) return labels;
      cv::Mat m = labels.clone();
      m.setTo(0, labels != selectedColor_ + 1);
      return m;
    };
    if (ov.groundTruth && cam.groundTruth.size() == img.size())
      bgr = color::renderLabels(*set, only(cam.groundTruth), bgr, 1.0);
    if (ov.segmentation && cam.segmentation.size() == img.size())
      bgr = color::renderLabels(*set, only(cam.segmentation), bgr, ov.segmentationAlpha);
  }
  if (ov.accepted && cam.accepted.size() == img.size()) {
    cv::Mat tint(bgr.size(), CV_8UC3, cv::Scalar(255, 255, 0));  // cyan (BGR)
    cv::Mat blended;
    cv::addWeighted(bgr, 0.45, tint, 0.55, 0, blended);
    blended.copyTo(bgr, cam.accepted);
  }
  cv::Mat rgba;
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  if (!rgba.isContinuous()) rgba = rgba.clone();
  if (!cameraTex_) glGenTextures(1, &cameraTex_);
  glBindTexture(GL_TEXTURE_2D, cameraTex_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, img.cols, img.rows, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  glBindTexture(GL_TEXTURE_2D, 0);
  cameraTexW_ = img.cols;
  cameraTexH_ = img.rows;
  return cameraTex_;
}

unsigned int Workbench::mapSliceTexture(int y) {
  const auto set = currentModels();
  if (!set) return 0;
  y = std::clamp(y, 0, 255);
  const bool newModels = set.get() != sliceModels_ || !sliceMap_;
  if (!newModels && y == sliceY_ && sliceTex_) return sliceTex_;
  if (newModels) {
    if (!sliceMap_) sliceMap_ = std::make_unique<color::ColorMap>();
    if (stream_ && loadedMap_)
      *sliceMap_ = loadedMap_->map;
    else
      color::buildColorMap(*set, *sliceMap_);
    sliceModels_ = set.get();
  }
  sliceY_ = y;
  const int n = color::ColorMap::kSide;
  std::vector<uint8_t> rgba(static_cast<size_t>(n) * n * 4);
  for (int icr = 0; icr < n; ++icr)
    for (int icb = 0; icb < n; ++icb) {
      const color::Label l = sliceMap_->cell(y >> 1, icb, icr);
      uint8_t* d = &rgba[(static_cast<size_t>(n - 1 - icr) * n + icb) * 4];  // Cr up
      if (l > 0 && l <= set->size()) {
        const auto& c = set->at(l).display;
        d[0] = c.r, d[1] = c.g, d[2] = c.b;
      } else {
        d[0] = d[1] = d[2] = 28;
      }
      d[3] = 255;
    }
  if (!sliceTex_) glGenTextures(1, &sliceTex_);
  glBindTexture(GL_TEXTURE_2D, sliceTex_);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  return sliceTex_;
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
  if (!io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) setFrame(frame_ + 1);
  if (!io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow))) setFrame(frame_ - 1);
  if (!io.KeyCtrl && ImGui::IsKeyPressed('P', false)) stepPhase();
  if (!io.KeyCtrl && ImGui::IsKeyPressed('C', false)) stepColor();
  if (io.KeyCtrl && ImGui::IsKeyPressed('R', false)) openRunDialog();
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
    if (ImGui::MenuItem("Run learning...", "Ctrl+R", false, !job_.running())) openRunDialog();
    if (ImGui::MenuItem("Cancel run", nullptr, false, job_.running())) job_.cancel();
    ImGui::Separator();
    if (ImGui::MenuItem(playing_ ? "Pause" : "Play", "Space")) playing_ = !playing_;
    if (ImGui::MenuItem("Step", "Right")) setFrame(frame_ + 1);
    if (ImGui::MenuItem("Back", "Left")) setFrame(frame_ - 1);
    if (ImGui::MenuItem("Next phase", "P")) stepPhase();
    if (ImGui::MenuItem("Next color", "C")) stepColor();
    if (ImGui::MenuItem("Restart")) setFrame(0);
    ImGui::EndMenu();
  }
  ImGui::SameLine(ImGui::GetWindowWidth() * 0.45f);
  ImGui::TextDisabled("%s%s", world_.name.c_str(), dirty_ ? " (unsaved)" : "");
  ImGui::EndMainMenuBar();
}

void Workbench::drawRunDialog() {
  if (runDialog_) {
    ImGui::OpenPopup("Run learning");
    runDialog_ = false;
  }
  if (!ImGui::BeginPopupModal("Run learning", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  int seed = static_cast<int>(runReq_.seed);
  ImGui::SetNextItemWidth(160);
  if (ImGui::InputInt("seed", &seed)) runReq_.seed = static_cast<uint64_t>(std::max(0, seed));
  const char* cur = runReq_.illumination.empty() ? "(world default)" : runReq_.illumination.c_str();
  ImGui::SetNextItemWidth(220);
  if (ImGui::BeginCombo("illumination", cur)) {
    if (ImGui::Selectable("(world default)", runReq_.illumination.empty())) runReq_.illumination.clear();
    for (const auto& il : world_.illuminations)
      if (ImGui::Selectable(il.name.c_str(), runReq_.illumination == il.name)) runReq_.illumination = il.name;
    ImGui::EndCombo();
  }
  ImGui::Checkbox("recovery (beyond the paper)", &runReq_.recovery);
  ImGui::SetNextItemWidth(320);
  ImGui::InputText("run log (optional)", runLogBuf_, sizeof runLogBuf_);
  if (!violations_.empty())
    ImGui::TextColored(ImVec4(1, 0.5f, 0.3f, 1), "the world violates %zu constraint(s)", violations_.size());
  if (ImGui::Button("Start")) {
    LiveRunRequest r = runReq_;
    r.logPath = runLogBuf_;
    startLearningRun(r);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

void Workbench::drawModals() {
  drawRunDialog();
  if (overwritePrompt_) {
    ImGui::OpenPopup("Overwrite?");
    overwritePrompt_ = false;
  }
  if (ImGui::BeginPopupModal("Overwrite?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted(overwriteWhat_.c_str());
    if (ImGui::Button("Overwrite")) {
      if (overwriteAction_) overwriteAction_();
      overwriteAction_ = nullptr;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      overwriteAction_ = nullptr;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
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
    case Layout::Field:
      layoutPanel(Panel::Field, X, Y, W, H);
      break;
    case Layout::Camera:
      layoutPanel(Panel::Camera, X, Y, W, H);
      break;
    case Layout::ColorSpace:
      layoutPanel(Panel::ColorSpace, X, Y, W, H);
      break;
    case Layout::Run:
      layoutPanel(Panel::Field, X, Y, W * 0.55f, H * 0.70f);
      layoutPanel(Panel::Camera, X + W * 0.55f, Y, W * 0.45f, H * 0.70f);
      layoutPanel(Panel::RunControl, X, Y + H * 0.70f, W, H * 0.30f);
      break;
    case Layout::Export:
      layoutPanel(Panel::ColorsTable, X, Y, W * 0.55f, H);
      layoutPanel(Panel::Export, X + W * 0.55f, Y, W * 0.45f, H);
      break;
    case Layout::Editor:
      layoutPanel(Panel::WorldEditor, X, Y, W * 0.36f, H);
      layoutPanel(Panel::Field, X + W * 0.36f, Y, W * 0.64f, H);
      break;
  }
}

void Workbench::drawFrame() {
  pollJob();
  if (stream_) {
    if (auto v = stream_->takeFrame()) {
      showStreamFrame(state_, std::move(*v), loadedMap_.get());
      applyState();
    }
  }
  handleShortcuts();
  if (opt_.menuBar) drawMenuBar();
  syncFieldOverlay();
  placePanels();
  // Draw order fixed so overlapping/focus never depends on history.
  struct Entry {
    Panel p;
    void (*draw)(Workbench&);
  };
  const Entry panels[] = {{Panel::WorldEditor, drawWorldEditorPanel},
                          {Panel::ColorsTable, drawColorsTablePanel},
                          {Panel::Field, drawFieldPanel},
                          {Panel::RunControl, drawRunControlPanel},
                          {Panel::Camera, drawCameraPanel},
                          {Panel::ColorSpace, drawColorSpacePanel},
                          {Panel::Export, drawExportPanel}};
  for (const Entry& e : panels) {
    if (!visible(e.p)) continue;
    applyLayout(e.p);
    e.draw(*this);
  }
  drawModals();
  if (screenshot_ && screenshotPanel_) {
    if (ImGuiWindow* w = ImGui::FindWindowByName(panelTitle(*screenshotPanel_))) {
      const float s = ImGui::GetIO().DisplayFramebufferScale.x;
      screenshot_->x = static_cast<int>(w->Pos.x * s);
      screenshot_->y = static_cast<int>(w->Pos.y * s);
      screenshot_->w = static_cast<int>(w->Size.x * s);
      screenshot_->h = static_cast<int>(w->Size.y * s);
    }
    screenshotPanel_.reset();
  }
}

}  // namespace cp::views
