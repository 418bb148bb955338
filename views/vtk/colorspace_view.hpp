// ColorSpace: the YCbCr cube (0..255 box, x = Cb, y = Cr, z = Y), sample points
// colored by label and one translucent ellipsoid per Gaussian at k sigma.
#pragma once

#include <vector>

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
  // Emphasised label (index into the Gaussians / sample palette): its ellipsoid and
  // samples keep their colors, all others are dimmed. -1 = none (default); any other
  // negative value dims everything. Applies to the ellipsoids and the next setSamples.
  void setHighlight(int label);
  int highlight() const { return highlight_; }
  // Ellipsoid shells drawn at 1, 2 and 3 sigma (each can be toggled).
  void setShell(int k, bool on);  // k = 1..3
  bool shell(int k) const { return shells_[k - 1]; }
  void resetCamera();
  // Axis labels are drawn by ImGui over the image (no VTK text rendering).
  void drawAxisLabels(ImVec2 imageOrigin) const;

  // Maps (Y, Cb, Cr) to scene coordinates.
  static Eigen::Vector3d toScene(double y, double cb, double cr) { return {cb, cr, y}; }

 protected:
  void updateScene(int w, int h) override;

 private:
  void rebuildEllipsoids();
  bool shells_[3] = {true, true, true};
  bool ellipsoidsDirty_ = true;
  int highlight_ = -1;
  std::vector<GaussianDisplay> gaussians_;
  vtkSmartPointer<vtkPolyData> samples_;
  vtkSmartPointer<vtkActor> boxActor_, samplesActor_;
  std::vector<vtkSmartPointer<vtkActor>> ellipsoids_;
};

}  // namespace cp::views
