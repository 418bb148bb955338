#include "chromaplan/views/vtk/colorspace_view.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "chromaplan/views/colorspace_plane.hpp"
#include "chromaplan/views/run/colorspace_projection.hpp"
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

// Axis colors (Y, Cb, Cr): the lines in the scene and their names over it.
const Rgb kAxisRgb[3] = {{240, 240, 240}, {80, 140, 255}, {255, 90, 90}};
const ImU32 kAxisText[3] = {IM_COL32(240, 240, 240, 255), IM_COL32(130, 175, 255, 255), IM_COL32(255, 130, 130, 255)};

// A point of the shown box's axis of `channel` at `value`. The axes are box edges on the
// outline seen from the default direction: Y the front-left vertical edge, Cb the front
// left bottom edge, Cr the front right bottom edge (at the highest Cb).
Eigen::Vector3d axisPoint(const color::ChannelBox& b, int channel, double value) {
  double v[3] = {static_cast<double>(b.lo[0]), static_cast<double>(b.lo[1]), static_cast<double>(b.lo[2])};
  if (channel == 2) v[1] = b.hi[1];
  v[channel] = value;
  return ColorSpaceView::toScene(v[0], v[1], v[2]);
}

// Away from the box, across the axis of `channel` (ticks point this way).
Eigen::Vector3d outward(const color::ChannelBox& b, int channel) {
  const Eigen::Vector3d centre =
      ColorSpaceView::toScene((b.lo[0] + b.hi[0]) / 2.0, (b.lo[1] + b.hi[1]) / 2.0, (b.lo[2] + b.hi[2]) / 2.0);
  Eigen::Vector3d d = axisPoint(b, channel, (b.lo[channel] + b.hi[channel]) / 2.0) - centre;
  const Eigen::Vector3d along = axisPoint(b, channel, 1) - axisPoint(b, channel, 0);
  d -= d.dot(along) * along;
  return d.normalized();
}

// The default camera direction: from high Cb, low Cr, above, at 45 degrees to both,
// so that neither chroma axis is seen end-on.
const Eigen::Vector3d kViewFrom = Eigen::Vector3d(1, -1, 0.7).normalized();
}  // namespace

ColorSpaceView::ColorSpaceView() {
  box_ = vtkSmartPointer<vtkPolyData>::New();
  boxActor_ = makeFlatActor(box_);
  boxActor_->GetProperty()->SetLineWidth(2);
  samples_ = vtkSmartPointer<vtkPolyData>::New();
  samplesActor_ = makeFlatActor(samples_);
  samplesActor_->GetProperty()->SetPointSize(2);
  ren_->AddActor(boxActor_);
  ren_->AddActor(samplesActor_);
  ren_->SetBackground(0.10, 0.10, 0.12);
  rebuildBox();
  resetCamera();
}

ColorSpaceView::~ColorSpaceView() = default;

void ColorSpaceView::rebuildBox() {
  ColoredGeometry g;
  const color::ChannelBox& b = shown_;
  const Rgb grey{110, 110, 120};
  const Eigen::Vector3d lo = toScene(b.lo[0], b.lo[1], b.lo[2]), hi = toScene(b.hi[0], b.hi[1], b.hi[2]);
  auto corner = [&](int i) {
    return Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  };
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(i & bit)) g.polyline({corner(i), corner(i | bit)}, grey);
  const double tick = 0.035 * (hi - lo).maxCoeff();
  for (int c = 0; c < 3; ++c) {
    g.polyline({axisPoint(b, c, b.lo[c]), axisPoint(b, c, b.hi[c])}, kAxisRgb[c]);
    for (int t : ticks(b.lo[c], b.hi[c])) {
      const Eigen::Vector3d p = axisPoint(b, c, t);
      g.polyline({p, p + tick * outward(b, c)}, kAxisRgb[c]);
    }
  }
  g.assign(box_);
}

void ColorSpaceView::resetCamera() {
  vtkCamera* c = camera();
  c->ParallelProjectionOff();
  c->SetViewAngle(30);
  c->SetFocalPoint(0, 0, 0);
  c->SetPosition(kViewFrom.x(), kViewFrom.y(), kViewFrom.z());
  c->SetViewUp(0, 0, 1);
  fitPending_ = true;
}

void ColorSpaceView::fitCamera(double aspect) {
  fitPending_ = false;
  vtkCamera* c = camera();
  const color::ChannelBox& b = shown_;
  const Eigen::Vector3d lo = toScene(b.lo[0], b.lo[1], b.lo[2]), hi = toScene(b.hi[0], b.hi[1], b.hi[2]);
  const Eigen::Vector3d centre = (lo + hi) / 2;
  double f[3], p[3];
  c->GetFocalPoint(f);
  c->GetPosition(p);
  Eigen::Vector3d dir(p[0] - f[0], p[1] - f[1], p[2] - f[2]);
  if (dir.norm() < 1e-9) dir = kViewFrom;
  // The labels outside the box need a margin around its bounding sphere.
  const double d = distanceToFit(1.08 * (hi - lo).norm() / 2, c->GetViewAngle(), aspect);
  const Eigen::Vector3d pos = centre + d * dir.normalized();
  c->SetFocalPoint(centre.x(), centre.y(), centre.z());
  c->SetPosition(pos.x(), pos.y(), pos.z());
}

void ColorSpaceView::setDataBox(const color::ChannelBox& box) {
  if (box == data_) return;
  data_ = box;
  if (fullCube_) return;
  shown_ = box;
  rebuildBox();
  fitPending_ = true;
}

void ColorSpaceView::setFullCube(bool on) {
  fullCube_ = on;
  const color::ChannelBox next = on ? color::ChannelBox{} : data_;
  if (!(next == shown_)) {
    shown_ = next;
    rebuildBox();
  }
  fitPending_ = true;
}

void ColorSpaceView::setSamples(const std::vector<ColorSample>& samples, const std::vector<Rgb>& palette) {
  auto same = [](const ColorSample& a, const ColorSample& b) { return a.ycbcr == b.ycbcr && a.label == b.label; };
  if (samplesBuilt_ && highlight_ == sampleHighlight_ && palette == samplePalette_ &&
      std::equal(samples.begin(), samples.end(), sampleData_.begin(), sampleData_.end(), same))
    return;  // the same points in the same colors: no new geometry, so no new render
  samplesBuilt_ = true;
  samplePalette_ = palette;
  sampleHighlight_ = highlight_;
  ColoredGeometry g;
  for (const ColorSample& s : samples) {
    Rgb c = (s.label >= 0 && s.label < static_cast<int>(palette.size())) ? palette[s.label] : Rgb{150, 150, 150};
    if (highlight_ != -1 && s.label != highlight_) c = dimmed(c);
    g.vertex(toScene(s.ycbcr[0], s.ycbcr[1], s.ycbcr[2]), c);
  }
  g.assign(samples_);
  sampleData_ = samples;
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

void ColorSpaceView::updateScene(int w, int h) {
  if (ellipsoidsDirty_) rebuildEllipsoids();
  if (fitPending_) fitCamera(static_cast<double>(w) / std::max(h, 1));
  ren_->ResetCameraClippingRange(-10, 265, -10, 265, -10, 265);
}

Eigen::Vector2d ColorSpaceView::project(const Eigen::Vector3d& p) const {
  const double aspect = static_cast<double>(width()) / std::max(height(), 1);
  vtkMatrix4x4* m = camera()->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  double in[4] = {p.x(), p.y(), p.z(), 1}, out[4];
  m->MultiplyPoint(in, out);
  if (std::abs(out[3]) < 1e-12) return {-1e9, -1e9};
  return {(out[0] / out[3] + 1) / 2 * width(), (1 - out[1] / out[3]) / 2 * height()};
}

std::optional<int> ColorSpaceView::pick(const Eigen::Vector2d& px, double radius) const {
  std::optional<int> best;
  double bestD = radius * radius;
  auto consider = [&](const Eigen::Vector3d& scene, int id) {
    const double d = (project(scene) - px).squaredNorm();
    if (d <= bestD) bestD = d, best = id;
  };
  // A Gaussian's mean first: it is what a user points at, and samples crowd around it.
  for (size_t g = 0; g < gaussians_.size(); ++g)
    if (gaussians_[g].samples > 0) {
      const auto& m = gaussians_[g].mean;
      consider(toScene(m[0], m[1], m[2]), -1 - static_cast<int>(g));
    }
  if (best) return best;
  for (size_t i = 0; i < sampleData_.size(); ++i) {
    const auto& s = sampleData_[i].ycbcr;
    consider(toScene(s[0], s[1], s[2]), static_cast<int>(i));
  }
  return best;
}

void ColorSpaceView::drawOverlay(ImVec2 o, bool hovered) const {
  if (width() <= 0) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const color::ChannelBox& b = shown_;
  // Text centred at pixel `at`, kept inside the image so that no axis name is ever
  // skipped; a tick value that would overlap text already drawn is left out instead.
  std::vector<ImVec4> drawn;  // x0, y0, x1, y1 in image pixels
  auto text = [&](Eigen::Vector2d at, const char* s, ImU32 col, bool mayOverlap) {
    const ImVec2 size = ImGui::CalcTextSize(s);
    const float x = static_cast<float>(std::clamp(at.x() - size.x / 2, 2.0, std::max(2.0, width() - size.x - 2.0)));
    const float y = static_cast<float>(std::clamp(at.y() - size.y / 2, 2.0, std::max(2.0, height() - size.y - 2.0)));
    const ImVec4 r(x - 1, y, x + size.x + 1, y + size.y);
    if (!mayOverlap)
      for (const ImVec4& d : drawn)
        if (r.x < d.z && d.x < r.z && r.y < d.w && d.y < r.w) return;
    drawn.push_back(r);
    dl->AddText(ImVec2(o.x + x, o.y + y), col, s);
  };
  // Per axis: the screen direction across it, away from the box's centre.
  const Eigen::Vector2d centre =
      project(toScene((b.lo[0] + b.hi[0]) / 2.0, (b.lo[1] + b.hi[1]) / 2.0, (b.lo[2] + b.hi[2]) / 2.0));
  Eigen::Vector2d away[3];
  for (int c = 0; c < 3; ++c) {
    const Eigen::Vector2d a = project(axisPoint(b, c, b.lo[c])), z = project(axisPoint(b, c, b.hi[c]));
    const Eigen::Vector2d mid = (a + z) / 2;
    Eigen::Vector2d n =
        (z - a).norm() > 1e-6 ? Eigen::Vector2d(a.y() - z.y(), z.x() - a.x()).normalized() : Eigen::Vector2d(0, 1);
    if (n.dot(mid - centre) < 0) n = -n;
    away[c] = n;
    text(mid + 50 * n, channelName(c), kAxisText[c], true);
  }
  for (int c = 0; c < 3; ++c)
    for (int t : ticks(b.lo[c], b.hi[c])) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "%d", t);
      text(project(axisPoint(b, c, t)) + 18 * away[c], buf, IM_COL32(190, 190, 195, 255), false);
    }
  drawColorLegend(dl, ImVec2(o.x + width() - 4, o.y + 4), gaussians_);
  if (!hovered) return;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const auto hit = pick(Eigen::Vector2d(mouse.x - o.x, mouse.y - o.y), 6);
  if (!hit) return;
  if (*hit >= 0) {
    const ColorSample& s = sampleData_[*hit];
    const bool named = s.label >= 0 && s.label < static_cast<int>(gaussians_.size());
    ImGui::SetTooltip("%s pixel\nY %d  Cb %d  Cr %d", named ? gaussians_[s.label].name.c_str() : "unlabelled",
                      s.ycbcr[0], s.ycbcr[1], s.ycbcr[2]);
  } else {
    const GaussianDisplay& g = gaussians_[-1 - *hit];
    ImGui::SetTooltip("%s mean%s\nY %.1f  Cb %.1f  Cr %.1f\nsigma %.1f  %.1f  %.1f  (%d pixels)", g.name.c_str(),
                      g.valid ? "" : " (not valid)", g.mean[0], g.mean[1], g.mean[2], std::sqrt(g.var[0]),
                      std::sqrt(g.var[1]), std::sqrt(g.var[2]), g.samples);
  }
}

}  // namespace cp::views
