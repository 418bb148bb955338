// The Workbench's state: the document and player wired to the views, runs, the
// camera stream, export and the textures. The ImGui frame is in workbench_frame.cpp.
#include "chromaplan/views/workbench.hpp"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "chromaplan/color/color_map.hpp"
#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/color/segment.hpp"
#include "chromaplan/color/stats_json.hpp"
#include "chromaplan/color/ycbcr.hpp"
#include "chromaplan/plan/planner.hpp"
#include "chromaplan/run/run_outputs.hpp"
#include "chromaplan/util/atomic_file.hpp"
#include "chromaplan/util/errors.hpp"
#include "chromaplan/views/gl_texture.hpp"
#include "chromaplan/views/run/camera_stream.hpp"
#include "chromaplan/views/run/pixel_inspector.hpp"
#include "chromaplan/views/run/state_views.hpp"
#include "chromaplan/views/vtk/colorspace_view.hpp"
#include "chromaplan/views/vtk/field3d_view.hpp"

namespace cp::views {

Workbench::Workbench(const WorkbenchOptions& opt)
    : opt_(opt),
      field_(std::make_unique<Field3DView>()),
      colorSpace_(std::make_unique<ColorSpaceView>()),
      cameraTex_(std::make_unique<GlTexture>()),
      sliceTex_(std::make_unique<GlTexture>()) {
  const PanelRects start = opt.rects ? *opt.rects : tableLayout(opt.layout);
  for (const PanelSpec& s : panelTable()) visible(s.panel) = start[static_cast<size_t>(s.panel)].shown();
  if (opt.layout == Layout::Editor) field_->setTopDown(true);
  field_->setDragEnabled(true);
  doc_.setListener([this](DocumentChange c) { onDocumentChange(c); });
  player_.setListener([this] { applyState(); });
}

Workbench::~Workbench() = default;

// ---------------------------------------------------------------- world

void Workbench::onDocumentChange(DocumentChange c) {
  if (c == DocumentChange::ColorSelection) {
    applyState();
    return;
  }
  if (c == DocumentChange::MapCorrections) {
    cameraDirty_ = true;  // shownMap() and the slice follow the corrections' revision
    return;
  }
  if (!doc_.checkError().empty()) statusMessage = "constraint check failed: " + doc_.checkError();
  field_->setWorld(doc_.world());
}

void Workbench::setWorld(const World& w, const std::string& path) {
  doc_.set(w, path);
  worldReplaced();
}

void Workbench::worldReplaced() {
  noWorldRects_.reset();  // a world: the layout's places again (showWithoutWorld sets its own after this)
  field_->resetCamera();
  player_.reset();
  runRevision_.reset();
}

bool Workbench::loadWorldFile(const std::string& path, std::string* error) {
  const bool ok = reportFailure(
      [&] {
        doc_.load(path);
        worldReplaced();
        mapOverRun_ = false;
        setExportDir(exportDirFor(path));
        addRecent(RecentFile::Kind::World, path);
        statusMessage = "loaded " + path;
        if (autoRun_) startLearningRun(player_.request());
      },
      error);
  // The document is unchanged on failure: the previous world stays open, the error in a modal.
  if (!ok) showError(lastError_);
  return ok;
}

void Workbench::showError(const std::string& message) {
  lastError_ = message;
  statusMessage = message;
  errorText_ = message;
  errorPrompt_ = true;
}

bool Workbench::saveWorldFile(const std::string& path, std::string* error) {
  return reportFailure(
      [&] {
        doc_.save(path);
        statusMessage = "saved " + path;
      },
      error);
}

bool Workbench::reportFailure(const std::function<void()>& action, std::string* error) {
  try {
    action();
    return true;
  } catch (const std::exception& e) {
    lastError_ = e.what();
    statusMessage = lastError_;
    if (error) *error = lastError_;
    return false;
  }
}

// ---------------------------------------------------------------- run

bool Workbench::startLearningRun(const LiveRunRequest& req) {
  // As `learn --unknown-start`: a world with nothing to bootstrap from starts no doomed run.
  if (req.unknownStart)
    if (const std::string problem = Planner::unknownStartProblem(doc_.world()); !problem.empty()) {
      showError("unknown start: " + problem);
      return false;
    }
  const bool ok = player_.startLive(doc_.world(), req);
  if (ok) {
    mapOverRun_ = false;
    statusMessage = "learning run started (seed " + std::to_string(req.seed) + ")";
    startRevision_ = doc_.revision();
  }
  return ok;
}

bool Workbench::startReplay(const std::string& logPath) {
  const bool ok = player_.startReplay(doc_.world(), logPath);
  if (ok) {
    mapOverRun_ = false;
    statusMessage = "replaying " + logPath;
    startRevision_ = doc_.revision();
  }
  return ok;
}

bool Workbench::runStale() const {
  return player_.timeline() && runRevision_ && doc_.changedSince(*runRevision_);
}

bool Workbench::pollJob() {
  std::string err;
  switch (player_.poll(&err)) {
    case RunPlayer::JobOutcome::None:
      return false;
    case RunPlayer::JobOutcome::NoRun:
      statusMessage = err.empty() ? "run cancelled" : "run failed: " + err;
      lastError_ = statusMessage;
      return false;
    case RunPlayer::JobOutcome::Run:
      runRevision_ = startRevision_;
      break;
  }
  statusMessage = player_.timeline()->describe();
  return true;
}

void Workbench::applyState() {
  const RunState& state = player_.state();
  const World& world = doc_.world();
  const int selectedColor = doc_.selectedColor();
  const CameraFrameView& cam = state.camera;
  CameraSource src{cam.ycbcr, cam.segmentation, cam.groundTruth, cam.accepted, currentModels(), selectedColor};
  const CameraSource& old = cameraSource_;
  if (src.ycbcr.data != old.ycbcr.data || src.segmentation.data != old.segmentation.data ||
      src.groundTruth.data != old.groundTruth.data || src.accepted.data != old.accepted.data ||
      src.models != old.models || src.selectedColor != old.selectedColor) {
    cameraSource_ = std::move(src);
    cameraDirty_ = true;
  }
  // An opened color map over a run is what is shown: its Gaussians, and the frame's pixels
  // labelled by it (a stream's frames are segmented by the map already).
  std::vector<GaussianDisplay> gaussians = state.gaussians;
  std::vector<ColorSample> samples = state.samples;
  if (mapShown() && !stream_) {
    gaussians.clear();
    for (size_t k = 1; k <= loadedMap_->set.size(); ++k)
      gaussians.push_back(gaussianDisplay(loadedMap_->set, static_cast<color::Label>(k)));
    const cv::Mat& img = state.camera.ycbcr;
    if (const color::ColorMap* m = shownMap(); m && img.type() == CV_8UC3)
      samples = colorSamples(img, color::segment(*m, img), 4, [](int l) { return l > 0 ? l - 1 : -1; });
  }
  // Samples and ellipsoids index `gaussians`: find the selected color there by name.
  int highlight = -1;
  if (selectedColor >= 0 && selectedColor < static_cast<int>(world.colors.size()))
    for (size_t i = 0; i < gaussians.size(); ++i)
      if (gaussians[i].name == world.colors[selectedColor].name) highlight = static_cast<int>(i);
  // -2: a color is selected but has no Gaussian (not scheduled): every sample is dimmed.
  colorSpace_->setHighlight(selectedColor < 0 ? -1 : (highlight >= 0 ? highlight : -2));
  colorSpace_->setGaussians(gaussians);
  std::vector<Rgb> palette;
  for (const auto& g : gaussians) palette.push_back(g.rgb);
  colorSpace_->setSamples(samples, palette);
}

void Workbench::syncFieldOverlay() {
  FieldOverlay o = player_.state().field;
  o.highlighted = doc_.violatingObjects();
  o.selected = doc_.selected();
  o.selectedColor = doc_.selectedColor();
  if (!showFieldModes) o.modes.clear();
  field_->setOverlay(o);
}

std::shared_ptr<const color::ColorModelSet> Workbench::currentModels() const {
  if ((stream_ || mapOverRun_) && loadedMap_)
    return std::shared_ptr<const color::ColorModelSet>(loadedMap_, &loadedMap_->set);
  if (player_.timeline()) return player_.timeline()->modelsAt(player_.frame());
  if (loadedMap_) return std::shared_ptr<const color::ColorModelSet>(loadedMap_, &loadedMap_->set);
  return nullptr;
}

bool Workbench::mapShown() const {
  const auto set = currentModels();
  return loadedMap_ && set.get() == &loadedMap_->set;
}

std::vector<ColorRow> Workbench::colorRows() const {
  const World& w = doc_.world();
  auto worldIndex = [&](const std::string& name) {
    for (size_t i = 0; i < w.colors.size(); ++i)
      if (w.colors[i].name == name) return static_cast<int>(i);
    return -1;
  };
  std::vector<ColorRow> rows;
  if (mapShown()) {
    // The map's own colors: a map of another world (or none) lists what it holds.
    for (size_t k = 1; k <= loadedMap_->set.size(); ++k) {
      const GaussianDisplay g = gaussianDisplay(loadedMap_->set, static_cast<color::Label>(k));
      const int wi = worldIndex(g.name);
      rows.push_back({g.name, g.rgb, wi >= 0 && w.colors[wi].background, true, g, std::nullopt, wi});
    }
    return rows;
  }
  const RunState& st = player_.state();
  for (size_t i = 0; i < w.colors.size(); ++i) {
    const ColorDef& c = w.colors[i];
    const auto& sched = w.schedule.colors;
    const bool scheduled = std::find(sched.begin(), sched.end(), c.name) != sched.end();
    ColorRow r{c.name, c.display, c.background, scheduled, std::nullopt, std::nullopt, static_cast<int>(i)};
    for (const GaussianDisplay& g : st.gaussians)
      if (g.name == c.name) r.gaussian = g;
    for (const ColorProgressView& p : st.progress)
      if (p.name == c.name) r.progress = p;
    rows.push_back(std::move(r));
  }
  return rows;
}

void Workbench::setCameraStream(std::unique_ptr<CameraStream> s) {
  stream_ = std::move(s);
  if (stream_) {
    visible(Panel::Camera) = true;
    statusMessage = "camera stream: " + stream_->describe();
  }
}

void Workbench::takeStreamFrame() {
  if (!stream_) return;
  if (auto v = stream_->takeFrame())
    player_.updateState([&](RunState& s) { showStreamFrame(s, std::move(*v), loadedMap_.get()); });
}

// ---------------------------------------------------------------- export

color::MapBundle Workbench::exportBundle() {
  color::MapBundle bundle;
  const color::MapCorrections& painted = doc_.mapEditor().corrections();
  auto set = currentModels();
  if (!set) throw InputError("nothing to export: no run or color map loaded");
  if (loadedMap_ && set.get() == &loadedMap_->set) {
    bundle = *loadedMap_;
  } else {
    // A run: its final models (at frame 0 they are empty) unless the current frame is asked for.
    const RunTimeline* t = player_.timeline();
    if (t && !exportCurrentFrame_ && t->frameCount() > 0)
      if (auto last = t->modelsAt(t->frameCount() - 1)) set = last;
    bundle = color::bundleFromSet(*set);
  }
  bundle.corrections.insert(bundle.corrections.end(), painted.begin(), painted.end());
  color::applyCorrections(painted, bundle.map);
  return bundle;
}

bool Workbench::exportColorMaps(const std::string& dir, std::string* message) {
  try {
    const color::MapBundle bundle = exportBundle();
    ensureDirectory(dir);
    std::vector<std::string> notes;
    const auto written = writeColorMapExports(dir, bundle, &notes);
    std::string m =
        "wrote " + std::to_string(written.size()) + " files to " + dir + " (" + color::mapSummary(bundle) + ")";
    if (player_.timeline() && !stream_ && !mapOverRun_)
      m += exportCurrentFrame_ ? " (models at t " + std::to_string(player_.state().time).substr(0, 5) + " s)"
                               : std::string(" (the run's final models)");
    exportedCorrections_ = doc_.mapEditor().revision();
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
    const color::MapBundle bundle = exportBundle();
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) ensureDirectory(parent.string());
    writeFileAtomic(path, color::mapToJson(bundle).dump(2) + "\n");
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

// ---------------------------------------------------------------- textures

unsigned int Workbench::cameraTexture() {
  const cv::Mat& img = player_.state().camera.ycbcr;
  if (img.empty() || img.type() != CV_8UC3) return 0;
  if (!cameraDirty_ && cameraTex_->id()) return cameraTex_->id();
  cameraDirty_ = false;
  const auto set = currentModels();
  // With corrections painted, the frame is segmented again through the corrected map.
  // So is a run's frame under an opened color map: its segmentation is the run's, not the map's.
  CameraFrameView cam = player_.state().camera;
  if (!doc_.mapEditor().corrections().empty() || (mapShown() && !stream_))
    if (const color::ColorMap* m = shownMap()) cam.segmentation = color::segment(*m, cam.ycbcr);
  // The selected world color is drawn by its label in the shown models, found by name (a
  // map's labels need not follow the world's order); one the models lack draws nothing.
  int selectedLabel = -1;
  const int sel = doc_.selectedColor();
  if (set && sel >= 0 && sel < static_cast<int>(doc_.world().colors.size())) {
    selectedLabel = static_cast<int>(set->size());
    for (size_t k = 1; k <= set->size(); ++k)
      if (set->at(static_cast<color::Label>(k)).name == doc_.world().colors[sel].name)
        selectedLabel = static_cast<int>(k) - 1;
  }
  const cv::Mat rgba = composeCameraImage(cam, set.get(), cameraOverlay_, selectedLabel);
  return cameraTex_->upload(rgba.data, img.cols, img.rows, true);
}

const color::ColorMap* Workbench::shownMap() {
  const auto set = currentModels();
  if (!set) return nullptr;
  const uint64_t rev = doc_.mapEditor().revision();
  if (shownMap_ && set.get() == shownMapModels_ && rev == shownMapRevision_) return shownMap_.get();
  if (!shownMap_) shownMap_ = std::make_unique<color::ColorMap>();
  // A loaded map's table is authoritative (it may hold other models than Gaussians).
  if (loadedMap_ && set.get() == &loadedMap_->set)
    *shownMap_ = loadedMap_->map;
  else
    color::buildColorMap(*set, *shownMap_);
  color::applyCorrections(doc_.mapEditor().corrections(), *shownMap_);
  shownMapModels_ = set.get();
  shownMapRevision_ = rev;
  return shownMap_.get();
}

bool Workbench::correctPixels(const cv::Rect& box, int label) {
  const auto set = currentModels();
  const cv::Mat& img = player_.state().camera.ycbcr;
  if (!set || label < 0 || label > static_cast<int>(set->size())) return false;
  color::MapCorrection c = correctionOfBox(img, box, static_cast<color::Label>(label));
  const size_t cells = c.cells.size();
  const std::string what =
      (label ? "add " + std::to_string(cells) + " cells to " + set->at(static_cast<color::Label>(label)).name
             : "remove " + std::to_string(cells) + " cells from the map");
  if (!doc_.addCorrection(std::move(c), what)) return false;
  statusMessage = what + " (" + std::to_string(correctionCount()) + " corrections)";
  return true;
}

size_t Workbench::correctionCount() const {
  const size_t loaded = loadedMap_ ? loadedMap_->corrections.size() : 0;
  return loaded + doc_.mapEditor().corrections().size();
}

bool Workbench::openImage(const std::string& path, std::string* error) {
  const bool ok = reportFailure(
      [&] {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec) && !ec) throw InputError("file not found: " + path);
        const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
        if (bgr.empty()) throw InputError(path + ": not an image OpenCV can read");
        CameraFrameView frame;
        frame.ycbcr = color::toYcbcr(bgr);
        if (const color::ColorMap* m = shownMap()) frame.segmentation = color::segment(*m, frame.ycbcr);
        frame.caption = path;
        addRecent(RecentFile::Kind::Image, path);
        player_.updateState([&](RunState& s) { s.camera = std::move(frame); });
        visible(Panel::Camera) = true;
        cameraDirty_ = true;
        statusMessage = "opened image " + path;
      },
      error);
  if (!ok) showError(lastError_);
  return ok;
}

unsigned int Workbench::mapSliceTexture(Projection p, int slice) {
  const auto set = currentModels();
  if (!set) return 0;
  slice = std::clamp(slice, 0, 255);
  const uint64_t rev = doc_.mapEditor().revision();
  if (set.get() == sliceModels_ && rev == sliceRevision_ && p == sliceProjection_ && slice == sliceValue_ &&
      sliceTex_->id())
    return sliceTex_->id();
  const color::ColorMap* map = shownMap();
  sliceModels_ = set.get();
  sliceRevision_ = rev;
  sliceProjection_ = p;
  sliceValue_ = slice;
  const std::vector<uint8_t> rgba = mapSliceImage(*map, *set, p, slice);
  return sliceTex_->upload(rgba.data(), color::ColorMap::kSide, color::ColorMap::kSide, false);
}

std::optional<color::ChannelBox> Workbench::shownMapBounds() {
  const color::ColorMap* map = shownMap();
  if (!map) return std::nullopt;
  // shownMap() is keyed by the models and the corrections' revision: so are its bounds.
  if (boundsModels_ != shownMapModels_ || boundsRevision_ != shownMapRevision_) {
    mapBounds_ = color::labelledBounds(*map);
    boundsModels_ = shownMapModels_;
    boundsRevision_ = shownMapRevision_;
  }
  return mapBounds_;
}

}  // namespace cp::views
