#include "chromaplan/views/vtk/colorspace_view.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <cmath>

#include "chromaplan/views/vtk/vtk_geometry.hpp"

namespace cp::views {

namespace {
// Towards the background (0.10, 0.10, 0.12): what is not the selected color.
Rgb dimmed(const Rgb& c) {
  const Rgb bg{26, 26, 31};
  Rgb r;
  for (int i = 0; i < 3; ++i) r[i] = static_cast<uint8_t>((c[i] + 3 * bg[i]) / 4);
  return r;
}
}  // namespace

ColorSpaceView::ColorSpaceView() {
  ColoredGeometry box;
  const Rgb grey{110, 110, 120};
  const double L = 255;
  const Eigen::Vector3d c[8] = {{0, 0, 0}, {L, 0, 0}, {L, L, 0}, {0, L, 0}, {0, 0, L}, {L, 0, L}, {L, L, L}, {0, L, L}};
  const int edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                            {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (auto& e : edges) box.polyline({c[e[0]], c[e[1]]}, grey);
  // Axes from the origin: Cb (x) blue-ish, Cr (y) red-ish, Y (z) white.
  box.polyline({{0, 0, 0}, {L, 0, 0}}, Rgb{80, 140, 255});
  box.polyline({{0, 0, 0}, {0, L, 0}}, Rgb{255, 90, 90});
  box.polyline({{0, 0, 0}, {0, 0, L}}, Rgb{240, 240, 240});
  auto boxPd = vtkSmartPointer<vtkPolyData>::New();
  box.assign(boxPd);
  boxActor_ = makeFlatActor(boxPd);
  boxActor_->GetProperty()->SetLineWidth(2);
  samples_ = vtkSmartPointer<vtkPolyData>::New();
  samplesActor_ = makeFlatActor(samples_);
  samplesActor_->GetProperty()->SetPointSize(2);
  ren_->AddActor(boxActor_);
  ren_->AddActor(samplesActor_);
  ren_->SetBackground(0.10, 0.10, 0.12);
  resetCamera();
}

ColorSpaceView::~ColorSpaceView() = default;

void ColorSpaceView::resetCamera() {
  vtkCamera* c = camera();
  c->ParallelProjectionOff();
  c->SetViewAngle(30);
  c->SetFocalPoint(127.5, 127.5, 127.5);
  c->SetPosition(127.5 + 520, 127.5 - 420, 127.5 + 330);
  c->SetViewUp(0, 0, 1);
  ren_->ResetCameraClippingRange();
}

void ColorSpaceView::setSamples(const std::vector<ColorSample>& samples, const std::vector<Rgb>& palette) {
  ColoredGeometry g;
  for (const ColorSample& s : samples) {
    Rgb c = (s.label >= 0 && s.label < static_cast<int>(palette.size())) ? palette[s.label] : Rgb{150, 150, 150};
    if (highlight_ != -1 && s.label != highlight_) c = dimmed(c);
    g.vertex(toScene(s.ycbcr[0], s.ycbcr[1], s.ycbcr[2]), c);
  }
  g.assign(samples_);
}

void ColorSpaceView::setGaussians(const std::vector<GaussianDisplay>& g) {
  auto same = [](const GaussianDisplay& a, const GaussianDisplay& b) {
    return a.name == b.name && a.rgb == b.rgb && a.mean == b.mean && a.var == b.var && a.samples == b.samples &&
           a.valid == b.valid;
  };
  if (g.size() == gaussians_.size() && std::equal(g.begin(), g.end(), gaussians_.begin(), same)) return;
  gaussians_ = g;
  ellipsoidsDirty_ = true;
}

void ColorSpaceView::setHighlight(int label) {
  if (label == highlight_) return;
  highlight_ = label;
  ellipsoidsDirty_ = true;
}

void ColorSpaceView::setShell(int k, bool on) {
  if (k < 1 || k > 3 || shells_[k - 1] == on) return;
  shells_[k - 1] = on;
  ellipsoidsDirty_ = true;
}

void ColorSpaceView::rebuildEllipsoids() {
  ellipsoidsDirty_ = false;
  for (auto& a : ellipsoids_) ren_->RemoveActor(a);
  ellipsoids_.clear();
  // Inner shells opaque-ish, outer ones fainter; an invalid color is drawn faint.
  static const double kOpacity[3] = {0.55, 0.28, 0.13};
  for (size_t gi = 0; gi < gaussians_.size(); ++gi) {
    const GaussianDisplay& gd = gaussians_[gi];
    if (gd.samples <= 0) continue;
    // Selection: the selected color's shells a little stronger, the others faint.
    const double emphasis = highlight_ == -1 ? 1.0 : (static_cast<int>(gi) == highlight_ ? 1.4 : 0.2);
    for (int k = 1; k <= 3; ++k) {
      if (!shells_[k - 1]) continue;
      auto sphere = vtkSmartPointer<vtkSphereSource>::New();
      sphere->SetRadius(1.0);
      sphere->SetThetaResolution(24);
      sphere->SetPhiResolution(16);
      auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
      mapper->SetInputConnection(sphere->GetOutputPort());
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      const Eigen::Vector3d m = toScene(gd.mean[0], gd.mean[1], gd.mean[2]);
      auto sd = [&](int ch) { return std::max(0.5, k * std::sqrt(std::max(gd.var[ch], 0.0))); };
      actor->SetPosition(m.x(), m.y(), m.z());
      actor->SetScale(sd(1), sd(2), sd(0));
      actor->GetProperty()->SetColor(gd.rgb[0] / 255.0, gd.rgb[1] / 255.0, gd.rgb[2] / 255.0);
      actor->GetProperty()->SetOpacity(std::min(1.0, kOpacity[k - 1] * (gd.valid ? 1.0 : 0.4) * emphasis));
      actor->GetProperty()->SetAmbient(0.35);
      actor->GetProperty()->SetDiffuse(0.75);
      ren_->AddActor(actor);
      ellipsoids_.push_back(actor);
    }
  }
}

void ColorSpaceView::updateScene(int, int) {
  if (ellipsoidsDirty_) rebuildEllipsoids();
  ren_->ResetCameraClippingRange(-10, 265, -10, 265, -10, 265);
}

void ColorSpaceView::drawAxisLabels(ImVec2 o) const {
  if (width() <= 0) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  struct Label {
    Eigen::Vector3d p;
    const char* text;
    ImU32 col;
  };
  const Label labels[] = {{{275, 0, 0}, "Cb", IM_COL32(120, 170, 255, 255)},
                          {{0, 275, 0}, "Cr", IM_COL32(255, 120, 120, 255)},
                          {{0, 0, 275}, "Y", IM_COL32(240, 240, 240, 255)},
                          {{0, 0, 0}, "0", IM_COL32(180, 180, 180, 255)}};
  for (const Label& l : labels) {
    const Eigen::Vector2d px = worldToImage(l.p);
    if (px.x() < 0 || px.y() < 0 || px.x() > width() || px.y() > height()) continue;
    dl->AddText(ImVec2(o.x + static_cast<float>(px.x()) - 4, o.y + static_cast<float>(px.y()) - 7), l.col, l.text);
  }
}

}  // namespace cp::views
