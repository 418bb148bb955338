// ColorSpace: the YCbCr cube (x = Cb, y = Cr, z = Y), sample points colored by label
// and one translucent ellipsoid per Gaussian at 1, 2 and 3 sigma. The camera fits the
// part of the cube the data occupies (dataBox in views/run/colorspace_projection.hpp),
// or the whole cube; that box is drawn with its Y, Cb and Cr axes, ticks every 32 and
// their values (by ImGui over the image: no VTK text rendering).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "chromaplan/color/map_plane.hpp"
#include "chromaplan/views/view_data.hpp"
#include "chromaplan/views/vtk/vtk_texture_view.hpp"

#include <vtkActor.h>
#include <vtkPolyData.h>

namespace cp::views {

class ColorSpaceView : public VtkTextureView {
 public:
  ColorSpaceView();
  ~ColorSpaceView() override;

  // `palette[label]` colors samples; label -1 or out of range is grey.
  void setSamples(const std::vector<ColorSample>& samples, const std::vector<Rgb>& palette);
  void setGaussians(const std::vector<GaussianDisplay>& g);
  const std::vector<GaussianDisplay>& gaussians() const { return gaussians_; }
  size_t sampleCount() const { return sampleData_.size(); }
  // Emphasised label (index into the Gaussians / sample palette): its ellipsoid and
  // samples keep their colors, all others are dimmed. -1 = none (default); any other
  // negative value dims everything. Applies to the ellipsoids and the next setSamples.
  void setHighlight(int label);
  int highlight() const { return highlight_; }
  // Ellipsoid shells drawn at 1, 2 and 3 sigma (each can be toggled).
  void setShell(int k, bool on);  // k = 1..3
  bool shell(int k) const { return shells_[k - 1]; }

  // The box the data occupies; the camera is fitted to it again when it changes
  // (keeping the direction it looks from), unless the whole cube is shown.
  void setDataBox(const color::ChannelBox& box);
  // Full cube: the whole 0..255 cube is shown and fitted; off: the data box.
  void setFullCube(bool on);
  bool fullCube() const { return fullCube_; }
  const color::ChannelBox& shownBox() const { return shown_; }
  // The default direction, fitted to the shown box.
  void resetCamera();

  // Axis names, tick values and the legend, drawn by ImGui over the image at `imageOrigin`
  // (screen pixels); if the mouse is over a sample or a Gaussian's mean, a tooltip names
  // its color and gives its Y, Cb, Cr.
  void drawOverlay(ImVec2 imageOrigin, bool hovered) const;

  // Maps (Y, Cb, Cr) to scene coordinates.
  static Eigen::Vector3d toScene(double y, double cb, double cr) { return {cb, cr, y}; }

 protected:
  void updateScene(int w, int h) override;

 private:
  void rebuildEllipsoids();
  void rebuildBox();
  void fitCamera(double aspect);
  // The sample (>= 0) or Gaussian mean (-1 - index) drawn within `radius` pixels of `px`; nullopt if none.
  std::optional<int> pick(const Eigen::Vector2d& px, double radius) const;
  // Scene point -> image pixel through the camera as last rendered (no renderer state changed).
  Eigen::Vector2d project(const Eigen::Vector3d& p) const;

  bool shells_[3] = {true, true, true};
  bool ellipsoidsDirty_ = true;
  bool fitPending_ = true;
  bool fullCube_ = false;
  int highlight_ = -1;
  color::ChannelBox data_, shown_;  // both the whole cube until data arrive
  std::vector<GaussianDisplay> gaussians_;
  std::vector<ColorSample> sampleData_;
  // What the samples' geometry was built from: the workbench hands the samples over at every
  // new run frame, and most run frames show the same kept image (recorded_run.hpp).
  std::vector<Rgb> samplePalette_;
  int sampleHighlight_ = -1;
  bool samplesBuilt_ = false;
  vtkSmartPointer<vtkPolyData> samples_, box_;
  vtkSmartPointer<vtkActor> boxActor_, samplesActor_;
  std::vector<vtkSmartPointer<vtkActor>> ellipsoids_;
};

}  // namespace cp::views
