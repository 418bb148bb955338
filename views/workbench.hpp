// The Workbench: the world document (views/document/world_document.hpp), the run
// player (views/run_player.hpp), the views and textures that draw them, the export
// actions, and one drawFrame() that lays out every panel of the panel table
// (views/panels/panels.hpp) with the menus and dialogs. chromaplan-gui and
// chromaplan-snapshot both drive exactly this, so snapshots show the same pixels as
// the window (same ImGui OpenGL2 renderer, same VTK views).
// No VTK or ImGui here: the views are forward-declared; panels include what they draw.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/views/camera_image.hpp"
#include "chromaplan/views/document/world_document.hpp"
#include "chromaplan/views/file_dialog.hpp"
#include "chromaplan/views/panels/panels.hpp"
#include "chromaplan/views/run/colorspace_projection.hpp"
#include "chromaplan/views/run_player.hpp"

namespace cp::color {
class ColorMap;
class ColorModelSet;
struct MapBundle;
}  // namespace cp::color

namespace cp::views {

class CameraStream;
class ColorSpaceView;
class Field3DView;
class GlTexture;

struct WorkbenchOptions {
  Layout layout = Layout::All;
  // true: panels are pinned every frame (snapshots); false: first-use layout, then
  // the user's arrangement persists through imgui.ini.
  bool fixedLayout = false;
  bool menuBar = true;
  // Placement instead of the layout's column of the panel table (the interactive GUI's
  // assets/layout/default.ini); the panels it hides start hidden.
  std::optional<PanelRects> rects;
};

// One item of the menu bar. The menus are drawn from this list and the --script test's
// `menu` command runs an item by its path, so a menu action and its script twin are one
// function (workbench_menu.cpp).
struct MenuAction {
  std::string menu;      // "File", or "File/Recent files" for a submenu
  std::string label;     // "Open run log..."; "-" is a separator
  std::string shortcut;  // shown only; the keys are bound in handleShortcuts
  bool enabled = true;
  std::optional<bool> checked;
  std::function<void()> run;
  std::string tooltip;
};

// A file opened from the File menu, kept in File > Recent files (and the ini file).
struct RecentFile {
  enum class Kind { World, RunLog, ColorMap, Image } kind;
  std::string path;  // absolute
};

// One row of the Colors table: a color of the world, or of the color map when that is
// what is shown (File > Open color map, --map without a world), so the table lists the
// same colors as the Camera segmentation and Export use.
struct ColorRow {
  std::string name;
  Rgb rgb{128, 128, 128};
  bool background = false;
  bool scheduled = false;                     // in the world's schedule (learnt by a run)
  std::optional<GaussianDisplay> gaussian;    // none: not scheduled, or no run yet
  std::optional<ColorProgressView> progress;  // a run's turn of this color
  int worldColor = -1;                        // World::colors index of that name (selection), -1: none
};

// A PNG of the framebuffer (or a panel of it) the executable writes after rendering.
struct ScreenshotRequest {
  std::string path;
  int x = 0, y = 0, w = 0, h = 0;  // crop in framebuffer pixels; w == 0: whole frame
};

class Workbench {
 public:
  explicit Workbench(const WorkbenchOptions& opt = {});
  ~Workbench();
  Workbench(const Workbench&) = delete;
  Workbench& operator=(const Workbench&) = delete;

  // ---- the two halves the panels edit and play
  WorldDocument& document() { return doc_; }
  const WorldDocument& document() const { return doc_; }
  RunPlayer& player() { return player_; }
  const RunPlayer& player() const { return player_; }
  const World& world() const { return doc_.world(); }
  const RunTimeline* timeline() const { return player_.timeline(); }
  int frame() const { return player_.frame(); }
  const RunState& runState() const { return player_.state(); }

  // ---- a new world: the document, and the run dropped (a run belongs to its world)
  void setWorld(const World& w, const std::string& path);
  bool loadWorldFile(const std::string& path, std::string* error = nullptr);  // no prompt
  bool saveWorldFile(const std::string& path, std::string* error = nullptr);  // atomic (saveWorld)
  // Start a learning run (player().request()) whenever a world is loaded (the interactive GUI).
  void setAutoRun(bool on) { autoRun_ = on; }

  // ---- files from the File menu (workbench_files.cpp). Each shows an error in a modal
  // and keeps what was open on failure. A run log loads the world it names and replays
  // it; a color map is shown instead of the run's models until the next run.
  bool openRunLog(const std::string& path, std::string* error = nullptr);
  bool openColorMap(const std::string& path, std::string* error = nullptr);
  // Opens `path` as `kind` (world and run log prompt first if the world has unsaved edits).
  void requestOpenFile(RecentFile::Kind kind, const std::string& path);
  // File > Open ... dialogs (the file dialog, views/file_dialog.hpp).
  void showOpenDialog(RecentFile::Kind kind);
  FileDialog& fileDialog() { return fileDialog_; }
  // Most recent first, at most kMaxRecent, no duplicates. A missing file is "file not
  // found" in a modal and leaves the list.
  const std::vector<RecentFile>& recentFiles() const { return recent_; }
  bool openRecent(size_t index);
  static constexpr size_t kMaxRecent = 8;
  // Settings kept in the ini file ([Chromaplan][Settings]: Recent=, Tiled=,
  // ExportCurrentFrame=): read at start,
  // and `onSettings` is given the lines whenever they change.
  void applySettings(const std::vector<std::string>& lines);
  std::vector<std::string> settingsLines() const;
  std::function<void(const std::vector<std::string>&)> onSettings;
  // Without a world (--camera/--map alone): a world of the map's colors and no objects,
  // and the panels about the world (Field 3D, World editor, Run control) hidden.
  void showWithoutWorld(const std::shared_ptr<const color::MapBundle>& map);

  // ---- menus (workbench_menu.cpp)
  std::vector<MenuAction> menuActions();
  // Runs the enabled item "MENU/LABEL" (a trailing "..." may be left out); false and
  // *error if there is none or it is disabled.
  bool runMenuAction(const std::string& path, std::string* error);
  // Where the menu header "MENU" or the item "MENU/LABEL" was drawn in the last frame that
  // drew it (window pixels); a driver outside the app clicks there (the xdotool test).
  std::optional<PanelRect> menuItemRect(const std::string& path) const;

  // ---- layout: tiled panels (placed from the layout at start, when the window or UI scale
  // changes and on Reset layout, so none buries another; a panel moved in between stays) or
  // free windows (placed once, then the user's); View > Reset layout places and shows the
  // layout's panels again and tiles them.
  bool tiled() const { return tiled_; }
  void setTiled(bool on);
  void resetLayout();

  // ---- runs of the current world on the worker thread; the timeline is replaced when one ends
  bool startLearningRun(const LiveRunRequest& req);
  bool startReplay(const std::string& logPath);
  // Takes a finished job's run (called by drawFrame; public for headless callers).
  bool pollJob();
  void openRunDialog() { runDialog_ = true; }
  // Color models at the current frame (run) or of the loaded map (camera stream).
  std::shared_ptr<const color::ColorModelSet> currentModels() const;
  // The loaded color map's models are the ones shown (not a run's).
  bool mapShown() const;
  // The Colors table's rows: the shown map's colors (with its Gaussians) when mapShown(),
  // else the world's colors with the run's Gaussians and progress at the current frame.
  std::vector<ColorRow> colorRows() const;

  // ---- live camera stream (--camera) and a loaded color map (--map)
  void setCameraStream(std::unique_ptr<CameraStream> s);
  CameraStream* cameraStream() { return stream_.get(); }
  void setMapBundle(std::shared_ptr<const color::MapBundle> m) {
    loadedMap_ = std::move(m);
    shownMapModels_ = nullptr;
  }
  std::shared_ptr<const color::MapBundle> mapBundle() const { return loadedMap_; }

  // ---- pixel inspector and map corrections (Camera panel, views/run/pixel_inspector.hpp)
  // The map the Camera panel segments with: the models at the current frame (or the
  // loaded map's table) plus the corrections painted here; nullptr without models.
  const color::ColorMap* shownMap();
  // "Add to color `label`" (0: remove from map) for the shown image's pixels in `box`
  // (image pixels): one undo step in the document. False if the box holds no pixel.
  bool correctPixels(const cv::Rect& box, int label);
  // Corrections of the loaded map plus those painted here.
  size_t correctionCount() const;
  // Shows a photo in the Camera panel (File > Open image...), segmented by shownMap();
  // it stays until the run's frame changes. An unreadable file is an error in a modal.
  bool openImage(const std::string& path, std::string* error = nullptr);
  std::optional<cv::Rect> pixelSelection;   // image pixels; set by the Camera panel or a script
  std::optional<cv::Point> inspectedPixel;  // the inspector's pixel: hovered, or pinned by a snapshot

  // ---- export (Export panel): atomic writes, refuses to overwrite unless asked.
  // The directory defaults to DIR/STEM_export next to the world or log opened (absolute);
  // the models are the run's final ones unless exportCurrentFrame() (Export's "current
  // frame", kept in the ini file like the layout choice).
  bool exportCurrentFrame() const { return exportCurrentFrame_; }
  void setExportCurrentFrame(bool on);
  static std::string exportDirFor(const std::string& file);
  void setExportDir(const std::string& dir);
  // The Camera panel's frame at native size: FILE_raw.png (the image) and FILE_labels.png
  // (its segmentation by the shown map, unknown black). Existing files: *existing lists them.
  std::vector<std::string> cameraExportFiles(const std::string& dir) const;
  bool exportCamera(const std::string& dir, std::string* message);
  // Corrections painted since the last export (the quit prompt asks before they are lost).
  bool correctionsUnexported() const;
  bool exportColorMaps(const std::string& dir, std::string* message);
  bool exportStatsJson(const std::string& path, std::string* message);
  void requestScreenshot(const std::string& path, std::optional<Panel> panel = std::nullopt);
  std::optional<ScreenshotRequest> takeScreenshotRequest();
  char* exportDirBuffer() { return exportDir_; }
  size_t exportDirBufferSize() const { return sizeof exportDir_; }
  void promptOverwrite(const std::string& what, std::function<void()> action);
  // Runs `action` now, or after the "Overwrite?" prompt if some of `files` exist.
  void writeOrAsk(const std::vector<std::string>& files, std::function<void()> action);
  // The Export panel's buttons into the directory field (also the script's export-here).
  enum class Export { ColorMaps, StatsJson, Camera };
  void requestExport(Export what);

  // ---- frame
  void drawFrame();    // between ImGui::NewFrame() and ImGui::Render()
  void requestQuit();  // prompts if dirty or map corrections are not exported
  bool quitConfirmed() const { return quitConfirmed_; }
  void requestOpen(const std::string& path) { requestOpenFile(RecentFile::Kind::World, path); }
  // Title of the modal dialog drawn in the last frame ("" if none), and a button to press
  // in it on the next frame as if clicked (the --script test answers prompts with these).
  const std::string& shownModal() const { return shownModal_; }
  void pressModalButton(const std::string& label) { modalAnswer_ = label; }
  // An error shown in a modal ("Error") until dismissed; also the status line.
  void showError(const std::string& message);
  // A run is shown and the world was edited after it was started (or a run arrived that
  // was started from an earlier state). Only runs started here count; a timeline set
  // directly on the player is never stale.
  bool runStale() const;
  // View > UI scale: the scale shown as current, and the one the user picked (taken once
  // by the executable, which owns the ImGui session).
  void setUiScale(float s) { uiScale_ = s; }
  void requestUiScale(float s) { uiScaleRequest_ = s; }
  std::optional<float> takeUiScaleRequest();

  // ---- views and panel state (panels/*.cpp use these)
  Field3DView& field() { return *field_; }
  ColorSpaceView& colorSpace() { return *colorSpace_; }
  bool& visible(Panel p) { return visible_[static_cast<int>(p)]; }
  CameraOverlayOptions& cameraOverlay() { return cameraOverlay_; }
  const WorkbenchOptions& options() const { return opt_; }
  unsigned int cameraTexture();  // uploads the composited camera image when needed
  // The shown map's plane of projection `p` through `slice` (128x128 cells, see
  // mapSliceImage), each cell in its label's display color; 0 if no models.
  unsigned int mapSliceTexture(Projection p, int slice);
  // The box holding the shown map's labelled cells (nullopt: none, or no models).
  std::optional<color::ChannelBox> shownMapBounds();
  // Color space panel: the 2D projection shown (nullopt: the 3D view), and each
  // projection's slice value of its third channel.
  std::optional<Projection> colorSpacePlane;
  std::array<int, kProjectionCount> planeSlice{128, 128, 128};
  bool showFieldLegend = true;     // Field 3D: the marker legend
  bool showFieldModes = true;      // Field 3D: an unknown start's pose modes while bootstrapping
  bool showTimelineEvents = true;  // Run control: the event ticks under the slider
  void invalidateCamera() { cameraDirty_ = true; }
  std::string statusMessage;

 private:
  // Runs a file action; on an exception shows it in the status line and in *error, and returns false.
  bool reportFailure(const std::function<void()>& action, std::string* error);
  // workbench.cpp
  void onDocumentChange(DocumentChange c);
  void worldReplaced();  // new camera, the run dropped
  void applyState();
  void syncFieldOverlay();
  void takeStreamFrame();
  color::MapBundle exportBundle();  // what Export writes: the shown models or map, with the corrections
  // workbench_frame.cpp (ImGui)
  void placePanels();
  void handleShortcuts();
  void drawMenuBar();
  void drawModals();
  void drawRunDialog();
  void locateScreenshotPanel();
  bool modalButton(const char* label);  // ImGui::Button, or pressed by pressModalButton
  void resolvePending(bool proceed);    // the unsaved-changes prompt's answer
  void openFile(RecentFile::Kind kind, const std::string& path);
  void addRecent(RecentFile::Kind kind, const std::string& path);
  void settingsChanged();
  void drawMenus(const std::vector<MenuAction>& items);

  WorkbenchOptions opt_;
  WorldDocument doc_;
  RunPlayer player_;
  bool autoRun_ = false;
  std::string lastError_;
  uint64_t startRevision_ = 0;           // document revision the running job started from
  std::optional<uint64_t> runRevision_;  // ... and the shown run's

  std::unique_ptr<CameraStream> stream_;
  std::shared_ptr<const color::MapBundle> loadedMap_;
  char exportDir_[1024] = {0};
  bool exportCurrentFrame_ = false;
  uint64_t exportedCorrections_ = 0;  // mapEditor().revision() at the last export
  bool mapOverRun_ = false;           // File > Open color map: its models are shown, not the run's
  std::optional<ScreenshotRequest> screenshot_;
  std::optional<Panel> screenshotPanel_;

  std::unique_ptr<Field3DView> field_;
  std::unique_ptr<ColorSpaceView> colorSpace_;
  bool visible_[static_cast<int>(Panel::Count)];
  std::array<PanelRect, static_cast<int>(Panel::Count)> rects_{};  // pixels, set by placePanels
  CameraOverlayOptions cameraOverlay_;
  std::unique_ptr<GlTexture> cameraTex_, sliceTex_;
  bool cameraDirty_ = true;
  // What the camera texture shows, held so that no buffer is freed and reused at the same
  // address: a new run frame that shows the same kept image composes and uploads nothing.
  struct CameraSource {
    cv::Mat ycbcr, segmentation, groundTruth, accepted;
    std::shared_ptr<const color::ColorModelSet> models;
    int selectedColor = -1;
  };
  CameraSource cameraSource_;
  const void* sliceModels_ = nullptr;
  int sliceValue_ = -1;
  Projection sliceProjection_ = Projection::CbCr;
  uint64_t sliceRevision_ = ~uint64_t{0};
  std::optional<color::ChannelBox> mapBounds_;  // shownMapBounds(), for the key:
  const void* boundsModels_ = nullptr;
  uint64_t boundsRevision_ = ~uint64_t{0};
  std::unique_ptr<color::ColorMap> shownMap_;  // see shownMap(); its key:
  const void* shownMapModels_ = nullptr;
  uint64_t shownMapRevision_ = ~uint64_t{0};

  // menus and dialogs
  bool runDialog_ = false;
  char runLogBuf_[512] = {0};
  std::string overwriteWhat_;
  std::function<void()> overwriteAction_;
  bool overwritePrompt_ = false;
  enum class Pending { None, Quit, Open } pending_ = Pending::None;
  std::string pendingPath_;
  RecentFile::Kind pendingKind_ = RecentFile::Kind::World;
  FileDialog fileDialog_;
  RecentFile::Kind dialogKind_ = RecentFile::Kind::World;
  bool dialogSave_ = false;
  std::vector<RecentFile> recent_;
  std::vector<std::pair<std::string, PanelRect>> menuRects_;  // menuItemRect(): path, rect
  bool tiled_ = true, resetLayout_ = false;
  std::optional<std::array<PanelRect, static_cast<int>(Panel::Count)>> tiledRects_;  // rects_ when last tiled
  std::optional<PanelRects> noWorldRects_;  // showWithoutWorld(): the four panels fill the window
  bool openPrompt_ = false;
  bool quitConfirmed_ = false;
  std::string shownModal_, modalAnswer_;
  std::string errorText_;
  bool errorPrompt_ = false;
  float uiScale_ = 1.0f;
  std::optional<float> uiScaleRequest_;
};

}  // namespace cp::views
