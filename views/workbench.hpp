// The Workbench: all GUI state (world being edited, undo history, run timeline,
// views, panel visibility) and one drawFrame() that lays out every ImGui panel.
// chromaplan-gui and chromaplan-snapshot both drive exactly this, so snapshots
// show the same pixels as the window (same ImGui OpenGL2 renderer, same VTK views).
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chromaplan/color/map_bundle.hpp"
#include "chromaplan/views/edit_history.hpp"
#include "chromaplan/views/run/camera_stream.hpp"
#include "chromaplan/views/run/recorded_run.hpp"
#include "chromaplan/views/run/run_job.hpp"
#include "chromaplan/views/run_timeline.hpp"
#include "chromaplan/views/vtk/colorspace_view.hpp"
#include "chromaplan/views/vtk/field3d_view.hpp"
#include "chromaplan/world/constraints.hpp"
#include "chromaplan/world/world.hpp"

namespace cp::views {

enum class Panel { Field, Camera, ColorSpace, ColorsTable, RunControl, WorldEditor, Export, Count };
const char* panelTitle(Panel p);

// Which panels a frame shows and how they are placed.
enum class Layout { All, Field, Camera, ColorSpace, Editor, Run, Export };
// all|field|camera|colorspace|editor|run (field + camera + run control)|export (colors + export)
std::optional<Layout> layoutFromString(const std::string& s);

struct WorkbenchOptions {
  Layout layout = Layout::All;
  // true: panels are pinned every frame (snapshots); false: first-use layout, then
  // the user's arrangement persists through imgui.ini.
  bool fixedLayout = false;
  bool menuBar = true;
};

struct CameraOverlayOptions {
  bool segmentation = true;
  float segmentationAlpha = 0.5f;
  bool groundTruth = false;
  bool expectedRegion = true;
  bool foundRegion = true;
  bool accepted = true;    // candidate mask (pixels learnt from)
  bool detections = true;  // recognised landmark boxes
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

  // ---- world and editing
  void setWorld(const World& w, const std::string& path);
  bool loadWorldFile(const std::string& path, std::string* error = nullptr);  // no prompt
  bool saveWorldFile(const std::string& path, std::string* error = nullptr);  // atomic (saveWorld)
  const World& world() const { return world_; }
  const std::string& worldPath() const { return worldPath_; }
  bool dirty() const { return dirty_; }
  const std::vector<ConstraintViolation>& violations() const { return violations_; }
  std::vector<int> violatingObjects() const;
  int objectIndex(const std::string& id) const;
  int selected() const { return selected_; }
  void select(int objectIndex) { selected_ = objectIndex; }
  // Workbench-wide selected color (World::colors index, -1 = none): emphasised in the
  // Color space view, the only label in the Camera segmentation, outlined in Field 3D.
  int selectedColor() const { return selectedColor_; }
  void selectColor(int colorIndex);
  int colorIndex(const std::string& name) const;  // -1 if the world has no such color

  // One discrete edit: snapshot for undo, apply, re-check constraints.
  void edit(const std::string& what, const std::function<void(World&)>& f);
  // Continuous edits (drag widgets): call right after the ImGui item with the
  // value already applied to mutableWorld(); snapshots on activation, commits on release.
  World& mutableWorld() { return world_; }
  void trackItemEdit(const char* what);
  void worldChanged();  // after any change to mutableWorld()
  bool moveObject(const std::string& id, double dx, double dy);
  bool undo();
  bool redo();
  const EditHistory& history() const { return history_; }
  // Start a learning run (runRequest()) whenever a world is loaded (the interactive GUI).
  void setAutoRun(bool on) { autoRun_ = on; }

  // ---- run timeline
  // Learning run / log replay on the worker thread; the timeline is replaced when it ends.
  bool startLearningRun(const LiveRunRequest& req);
  bool startReplay(const std::string& logPath);
  const RunJob& job() const { return job_; }
  RunJob& job() { return job_; }
  void cancelRun() { job_.cancel(); }
  // Takes a finished job's run (called by drawFrame; public for headless callers).
  bool pollJob();
  LiveRunRequest& runRequest() { return runReq_; }
  void openRunDialog() { runDialog_ = true; }
  void stepPhase();
  void stepColor();
  void setTimeline(std::unique_ptr<RunTimeline> t);
  const RunTimeline* timeline() const { return timeline_.get(); }
  int frame() const { return frame_; }
  void setFrame(int f);
  bool playing() const { return playing_; }
  void setPlaying(bool p) { playing_ = p; }
  void advance(double dtSeconds);  // moves the frame while playing
  const RunState& runState() const { return state_; }
  // Color models at the current frame (run) or of the loaded map (camera stream).
  std::shared_ptr<const color::ColorModelSet> currentModels() const;

  // ---- live camera stream (--camera) and a loaded color map (--map)
  void setCameraStream(std::unique_ptr<CameraStream> s);
  CameraStream* cameraStream() { return stream_.get(); }
  void setMapBundle(std::shared_ptr<const color::MapBundle> m) { loadedMap_ = std::move(m); }
  std::shared_ptr<const color::MapBundle> mapBundle() const { return loadedMap_; }

  // ---- export (Export panel): atomic writes, refuses to overwrite unless asked
  // Files writeColorMapExports + stats would create in `dir` that already exist.
  std::vector<std::string> existingExportFiles(const std::string& dir) const;
  bool exportColorMaps(const std::string& dir, std::string* message);
  bool exportStatsJson(const std::string& path, std::string* message);
  void requestScreenshot(const std::string& path, std::optional<Panel> panel = std::nullopt);
  std::optional<ScreenshotRequest> takeScreenshotRequest();
  char* exportDirBuffer() { return exportDir_; }
  size_t exportDirBufferSize() const { return sizeof exportDir_; }
  void promptOverwrite(const std::string& what, std::function<void()> action);

  // ---- frame
  void drawFrame();    // between ImGui::NewFrame() and ImGui::Render()
  void requestQuit();  // prompts if dirty
  bool quitConfirmed() const { return quitConfirmed_; }
  void requestOpen(const std::string& path);  // prompts if dirty

  // ---- views and panel state (panels/*.cpp use these)
  Field3DView& field() { return field_; }
  ColorSpaceView& colorSpace() { return colorSpace_; }
  bool& visible(Panel p) { return visible_[static_cast<int>(p)]; }
  CameraOverlayOptions& cameraOverlay() { return cameraOverlay_; }
  const WorkbenchOptions& options() const { return opt_; }
  unsigned int cameraTexture();  // uploads the composited camera image when needed
  // Color-map slice at luma Y (128x128 cells, x = Cb, y = Cr) of the models at the
  // current frame, each cell in its label's display color; 0 if no models.
  unsigned int mapSliceTexture(int y);
  bool showMapSlice = false;
  int mapSliceY = 128;
  void invalidateCamera() { cameraDirty_ = true; }
  std::string statusMessage;

 private:
  void layoutPanel(Panel p, float x, float y, float w, float h);
  void placePanels();
  void applyLayout(Panel p);
  void handleShortcuts();
  void drawMenuBar();
  void drawModals();
  void syncFieldOverlay();
  void drawRunDialog();
  void applyState();

  WorkbenchOptions opt_;
  World world_;
  std::string worldPath_;
  bool dirty_ = false;
  std::vector<ConstraintViolation> violations_;
  EditHistory history_;
  std::optional<World> pendingBefore_;
  int selected_ = -1;
  int selectedColor_ = -1;

  std::unique_ptr<RunTimeline> timeline_;
  int frame_ = 0;
  bool playing_ = false;
  double playAccum_ = 0;
  RunState state_;
  RunJob job_;
  LiveRunRequest runReq_;
  bool runDialog_ = false;
  bool autoRun_ = false;
  char runLogBuf_[512] = {0};
  std::unique_ptr<CameraStream> stream_;
  std::shared_ptr<const color::MapBundle> loadedMap_;
  char exportDir_[512] = "export";
  std::optional<ScreenshotRequest> screenshot_;
  std::optional<Panel> screenshotPanel_;
  std::string overwriteWhat_;
  std::function<void()> overwriteAction_;
  bool overwritePrompt_ = false;

  Field3DView field_;
  ColorSpaceView colorSpace_;
  bool visible_[static_cast<int>(Panel::Count)];
  std::array<std::array<float, 4>, static_cast<int>(Panel::Count)> rects_{};
  CameraOverlayOptions cameraOverlay_;
  unsigned int cameraTex_ = 0;
  bool cameraDirty_ = true;
  int cameraTexW_ = 0, cameraTexH_ = 0;
  unsigned int sliceTex_ = 0;
  const void* sliceModels_ = nullptr;
  int sliceY_ = -1;
  std::unique_ptr<color::ColorMap> sliceMap_;

  enum class Pending { None, Quit, Open } pending_ = Pending::None;
  std::string pendingPath_;
  bool openPrompt_ = false;
  bool quitConfirmed_ = false;
  char pathBuf_[512] = {0};
  bool openDialog_ = false, saveAsDialog_ = false;
  std::string lastError_;
};

}  // namespace cp::views
