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

#include "edit_history.hpp"
#include "run_timeline.hpp"
#include "vtk/colorspace_view.hpp"
#include "vtk/field3d_view.hpp"
#include "world/constraints.hpp"
#include "world/world.hpp"

namespace cp::views {

enum class Panel { Field, Camera, ColorSpace, ColorsTable, RunControl, WorldEditor, Export, Count };
const char* panelTitle(Panel p);

// Which panels a frame shows and how they are placed.
enum class Layout { All, Field, Camera, ColorSpace, Editor };
std::optional<Layout> layoutFromString(const std::string& s);  // all|field|camera|colorspace|editor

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

  // ---- run timeline
  void setTimeline(std::unique_ptr<RunTimeline> t);
  const RunTimeline* timeline() const { return timeline_.get(); }
  int frame() const { return frame_; }
  void setFrame(int f);
  bool playing() const { return playing_; }
  void setPlaying(bool p) { playing_ = p; }
  void advance(double dtSeconds);  // moves the frame while playing
  const RunState& runState() const { return state_; }

  // ---- frame
  void drawFrame();  // between ImGui::NewFrame() and ImGui::Render()
  void requestQuit();             // prompts if dirty
  bool quitConfirmed() const { return quitConfirmed_; }
  void requestOpen(const std::string& path);  // prompts if dirty

  // ---- views and panel state (panels/*.cpp use these)
  Field3DView& field() { return field_; }
  ColorSpaceView& colorSpace() { return colorSpace_; }
  bool& visible(Panel p) { return visible_[static_cast<int>(p)]; }
  CameraOverlayOptions& cameraOverlay() { return cameraOverlay_; }
  const WorkbenchOptions& options() const { return opt_; }
  unsigned int cameraTexture();  // uploads the composited camera image when needed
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

  WorkbenchOptions opt_;
  World world_;
  std::string worldPath_;
  bool dirty_ = false;
  std::vector<ConstraintViolation> violations_;
  EditHistory history_;
  std::optional<World> pendingBefore_;
  int selected_ = -1;

  std::unique_ptr<RunTimeline> timeline_;
  int frame_ = 0;
  bool playing_ = false;
  double playAccum_ = 0;
  RunState state_;

  Field3DView field_;
  ColorSpaceView colorSpace_;
  bool visible_[static_cast<int>(Panel::Count)];
  std::array<std::array<float, 4>, static_cast<int>(Panel::Count)> rects_{};
  CameraOverlayOptions cameraOverlay_;
  unsigned int cameraTex_ = 0;
  bool cameraDirty_ = true;
  int cameraTexW_ = 0, cameraTexH_ = 0;

  enum class Pending { None, Quit, Open } pending_ = Pending::None;
  std::string pendingPath_;
  bool openPrompt_ = false;
  bool quitConfirmed_ = false;
  char pathBuf_[512] = {0};
  bool openDialog_ = false, saveAsDialog_ = false;
  std::string lastError_;
};

}  // namespace cp::views
