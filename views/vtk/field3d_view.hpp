// Field3D: the world model as a 3D scene - carpet, lines, walls, goals, beacons and
// every other object as flat colored quads (World::placedRegions), plus the robot,
// target pose, planned path, trajectory and particles (and an unknown start's pose
// modes while bootstrapping), over a 0.5 m metric grid.
// Orbit/pan/zoom with the mouse; top-down toggle (orthographic) in which objects can
// be dragged. legend() names the markers drawn; groundAt() gives the cursor's field x/y.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "chromaplan/views/view_data.hpp"
#include "chromaplan/views/vtk/vtk_texture_view.hpp"
#include "chromaplan/world/world.hpp"

#include <vtkActor.h>
#include <vtkPolyData.h>

namespace cp::views {

class Field3DView : public VtkTextureView {
 public:
  Field3DView();
  ~Field3DView() override;

  void setWorld(const World& w);
  void setOverlay(const FieldOverlay& o);
  const FieldOverlay& overlay() const { return overlay_; }

  bool topDown() const { return topDown_; }
  void setTopDown(bool on);  // also resets the camera
  void resetCamera();

  // Dragging objects in the top-down view (the editor enables it).
  struct Drag {
    enum class Phase { Begin, Move, End } phase;
    int object = -1;
    Eigen::Vector2d world;  // where the object origin should go
  };
  void setDragEnabled(bool on) { dragEnabled_ = on; }
  std::optional<Drag> takeDrag();
  // Top-down only: image pixel (top-left origin) -> ground-plane point.
  Eigen::Vector2d imageToGround(ImVec2 p) const;
  // Any view: the field point (metres, z = 0) under image pixel `p` of the last render,
  // none if the pixel's ray does not meet the ground in front of the camera.
  std::optional<Eigen::Vector2d> groundAt(ImVec2 p) const;

  // What the legend shows: one entry per kind of marker the scene draws now.
  struct LegendEntry {
    enum class Style { Solid, Outline, Box, Line, Dots, Grid } style;  // Solid/Outline: pose prisms; Box: regions
    Rgb rgb;
    std::string label;
  };
  std::vector<LegendEntry> legend() const;
  // Where each of the overlay's pose modes (unknown start's bootstrap) is in the last
  // render (image pixels, top-left origin, just above the marker), with its label; modes
  // off the image are left out.
  struct ModeLabel {
    ImVec2 at;
    std::string text;
    Rgb rgb;
  };
  std::vector<ModeLabel> modeLabels() const;
  static constexpr double kGridStep = 0.5;  // metres between grid lines
  bool gridVisible() const;
  void setGridVisible(bool on);

  void orbit(double dx, double dy) override;

 protected:
  void updateScene(int w, int h) override;
  bool handleMouse(ImVec2 imagePos, ImVec2 imageSize) override;

 private:
  void rebuildRegions(const Eigen::Vector3d& eye);  // regions, outlines, target lines
  void rebuildMarkers();                            // robot, target, paths, particles, modes
  void rebuildGrid();
  int pickObject(const Eigen::Vector2d& ground) const;

  World world_;
  FieldOverlay overlay_;
  bool topDown_ = false;
  bool regionsDirty_ = true, markersDirty_ = true;
  std::vector<std::vector<Eigen::Vector3d>> targetLines_;  // the target region's outlines (closed)
  Eigen::Vector3d lastEye_{1e9, 1e9, 1e9};
  int lastW_ = 0, lastH_ = 0;
  bool dragEnabled_ = false;
  int dragObject_ = -1;
  Eigen::Vector2d dragOffset_{0, 0};
  std::optional<Drag> pendingDrag_;

  vtkSmartPointer<vtkPolyData> regions_, outlines_, overlayGeom_, particles_, grid_;
  vtkSmartPointer<vtkActor> groundActor_, gridActor_, regionsActor_, outlinesActor_, overlayActor_, particlesActor_;
};

}  // namespace cp::views
