#include "chromaplan/views/vtk/field3d_view.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "chromaplan/util/math.hpp"
#include "chromaplan/views/vtk/vtk_geometry.hpp"

namespace cp::views {
namespace {

constexpr Rgb kRed{235, 40, 40};
constexpr Rgb kSelected{255, 170, 0};
constexpr Rgb kSelectedColor{255, 255, 255};  // outline of the selected color's regions
constexpr Rgb kGround{58, 58, 62};
constexpr Rgb kRobot{40, 200, 255};
constexpr Rgb kRobotTruth{150, 150, 160};
constexpr Rgb kTarget{230, 60, 230};
constexpr Rgb kPath{255, 140, 0};
constexpr Rgb kTrajectory{120, 200, 255};
constexpr Rgb kParticle{255, 90, 90};
constexpr Rgb kModeChosen{90, 255, 120};    // bootstrap: the chosen pose mode
constexpr Rgb kMode{255, 215, 60};          // ... another mode still open
constexpr Rgb kModeDropped{130, 130, 135};  // ... one that what was seen contradicted
constexpr Rgb kGrid{96, 96, 104};           // every 0.5 m
constexpr Rgb kGridMetre{140, 140, 150};    // every metre, and the axes through the centre
constexpr double kGridZ = 0.003;            // above the carpet and lines, below footprints (0.004+)

Eigen::Vector3d ground(double x, double y, double z = 0) {
  return {x, y, z};
}

// A triangular prism pointing along the pose heading.
void poseMarker(ColoredGeometry& g, const Pose2& p, const Rgb& c, double len, double height, bool solid) {
  const double cs = std::cos(p.theta), sn = std::sin(p.theta);
  auto at = [&](double fx, double fy, double z) { return ground(p.x + cs * fx - sn * fy, p.y + sn * fx + cs * fy, z); };
  const double w = len * 0.6;
  std::vector<Eigen::Vector3d> bottom{at(len * 0.6, 0, 0.01), at(-len * 0.4, w / 2, 0.01),
                                      at(-len * 0.4, -w / 2, 0.01)};
  std::vector<Eigen::Vector3d> top{at(len * 0.6, 0, height), at(-len * 0.4, w / 2, height),
                                   at(-len * 0.4, -w / 2, height)};
  if (solid) {
    g.polygon(top, c);
    const Rgb side{static_cast<uint8_t>(c[0] * 0.6), static_cast<uint8_t>(c[1] * 0.6),
                   static_cast<uint8_t>(c[2] * 0.6)};
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      g.polygon({bottom[i], bottom[j], top[j], top[i]}, side);
    }
  } else {
    g.polyline(bottom, c, true);
    g.polyline(top, c, true);
    for (int i = 0; i < 3; ++i) g.polyline({bottom[i], top[i]}, c);
  }
}

bool samePose(const Pose2& a, const Pose2& b) {
  return a.x == b.x && a.y == b.y && a.theta == b.theta;
}
bool sameModes(const std::vector<PoseModeView>& a, const std::vector<PoseModeView>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const PoseModeView& x, const PoseModeView& y) {
    return samePose(x.pose, y.pose) && x.label == y.label && x.chosen == y.chosen && x.alive == y.alive;
  });
}
Rgb modeColor(const PoseModeView& m) {
  return m.chosen ? kModeChosen : m.alive ? kMode : kModeDropped;
}
bool samePoses(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), samePose);
}
bool samePose(const std::optional<Pose2>& a, const std::optional<Pose2>& b) {
  return a.has_value() == b.has_value() && (!a || samePose(*a, *b));
}
// The workbench hands over the overlay every frame; only a different one is a change.
// What the regions and their outlines are drawn from (the rest moves at every run step).
bool sameRegionMarks(const FieldOverlay& a, const FieldOverlay& b) {
  return a.highlighted == b.highlighted && a.selected == b.selected && a.selectedColor == b.selectedColor &&
         a.targetRegion == b.targetRegion;
}
bool sameMarkers(const FieldOverlay& a, const FieldOverlay& b) {
  return samePose(a.robot, b.robot) && samePose(a.robotTruth, b.robotTruth) && samePose(a.target, b.target) &&
         a.path == b.path && samePoses(a.trajectory, b.trajectory) && samePoses(a.particles, b.particles) &&
         sameModes(a.modes, b.modes);
}

Rgb tint(const Rgb& a, const Rgb& b, double t) {
  Rgb r;
  for (int i = 0; i < 3; ++i) r[i] = static_cast<uint8_t>(std::lround(a[i] * (1 - t) + b[i] * t));
  return r;
}

}  // namespace

Field3DView::Field3DView() {
  regions_ = vtkSmartPointer<vtkPolyData>::New();
  grid_ = vtkSmartPointer<vtkPolyData>::New();
  outlines_ = vtkSmartPointer<vtkPolyData>::New();
  overlayGeom_ = vtkSmartPointer<vtkPolyData>::New();
  particles_ = vtkSmartPointer<vtkPolyData>::New();

  ColoredGeometry groundGeom;
  groundGeom.polygon({ground(-5, -4, -0.01), ground(5, -4, -0.01), ground(5, 4, -0.01), ground(-5, 4, -0.01)}, kGround);
  auto groundPd = vtkSmartPointer<vtkPolyData>::New();
  groundGeom.assign(groundPd);
  groundActor_ = makeFlatActor(groundPd);
  gridActor_ = makeFlatActor(grid_);
  regionsActor_ = makeFlatActor(regions_);
  outlinesActor_ = makeFlatActor(outlines_);
  outlinesActor_->GetProperty()->SetLineWidth(3);
  overlayActor_ = makeFlatActor(overlayGeom_);
  overlayActor_->GetProperty()->SetLineWidth(2);
  particlesActor_ = makeFlatActor(particles_);
  particlesActor_->GetProperty()->SetPointSize(3);
  for (auto* a : {groundActor_.Get(), regionsActor_.Get(), gridActor_.Get(), outlinesActor_.Get(), overlayActor_.Get(),
                  particlesActor_.Get()})
    ren_->AddActor(a);
  rebuildGrid();
  resetCamera();
}

Field3DView::~Field3DView() = default;

void Field3DView::setWorld(const World& w) {
  const bool sameField = w.field.length == world_.field.length && w.field.width == world_.field.width &&
                         w.field.border == world_.field.border;
  world_ = w;
  regionsDirty_ = markersDirty_ = true;
  if (!sameField) rebuildGrid();
}

// Lines every kGridStep over the carpet (field plus border, rounded out to the step),
// through the field centre (the world's origin); whole metres brighter.
void Field3DView::rebuildGrid() {
  const double halfX = std::ceil((world_.field.length / 2 + world_.field.border) / kGridStep) * kGridStep;
  const double halfY = std::ceil((world_.field.width / 2 + world_.field.border) / kGridStep) * kGridStep;
  ColoredGeometry g;
  auto shade = [](double v) {
    const double m = std::fabs(v - std::round(v));
    return m < 1e-6 ? kGridMetre : kGrid;
  };
  for (double x = -halfX; x <= halfX + 1e-9; x += kGridStep)
    g.polyline({ground(x, -halfY, kGridZ), ground(x, halfY, kGridZ)}, shade(x));
  for (double y = -halfY; y <= halfY + 1e-9; y += kGridStep)
    g.polyline({ground(-halfX, y, kGridZ), ground(halfX, y, kGridZ)}, shade(y));
  g.assign(grid_);
}

bool Field3DView::gridVisible() const {
  return gridActor_->GetVisibility() != 0;
}

void Field3DView::setGridVisible(bool on) {
  gridActor_->SetVisibility(on);
}

std::vector<Field3DView::LegendEntry> Field3DView::legend() const {
  using S = LegendEntry::Style;
  std::vector<LegendEntry> l;
  l.push_back({S::Solid, kRobot, overlay_.robot ? "estimated pose" : "start pose"});
  if (overlay_.robotTruth) l.push_back({S::Outline, kRobotTruth, "true pose"});
  if (overlay_.target) l.push_back({S::Outline, kTarget, "target pose (view)"});
  if (overlay_.targetRegion >= 0) l.push_back({S::Box, kTarget, "target region"});
  if (overlay_.path.size() >= 2) l.push_back({S::Line, kPath, "planned path"});
  if (overlay_.trajectory.size() >= 2) l.push_back({S::Line, kTrajectory, "trajectory"});
  if (!overlay_.particles.empty()) l.push_back({S::Dots, kParticle, "particles"});
  if (!overlay_.highlighted.empty()) l.push_back({S::Box, kRed, "constraint violation"});
  if (overlay_.selected >= 0) l.push_back({S::Box, kSelected, "selected object"});
  if (overlay_.selectedColor >= 0) l.push_back({S::Box, kSelectedColor, "selected color's regions"});
  // Bootstrap of an unknown start: one entry per kind of pose mode drawn.
  for (const bool chosen : {true, false})
    for (const bool alive : {true, false}) {
      bool any = false;
      for (const auto& m : overlay_.modes) any |= m.chosen == chosen && m.alive == alive;
      if (!any) continue;
      const PoseModeView kind{{}, "", chosen, alive};
      l.push_back({S::Outline, modeColor(kind),
                   chosen  ? "chosen pose mode"
                   : alive ? "other pose mode (open)"
                           : "pose mode dropped"});
    }
  if (gridVisible()) l.push_back({S::Grid, kGridMetre, "grid 0.5 m"});
  return l;
}

void Field3DView::setOverlay(const FieldOverlay& o) {
  // With a run playing only the markers move: the regions (most of the scene) are kept,
  // so neither they nor their GL buffers are built again.
  const bool regions = !sameRegionMarks(o, overlay_), markers = !sameMarkers(o, overlay_);
  if (!regions && !markers) return;
  overlay_ = o;
  regionsDirty_ |= regions;
  markersDirty_ |= markers;
}

void Field3DView::setTopDown(bool on) {
  topDown_ = on;
  resetCamera();
}

void Field3DView::resetCamera() {
  vtkCamera* c = camera();
  if (topDown_) {
    c->ParallelProjectionOn();
    c->SetFocalPoint(0, 0, 0);
    c->SetPosition(0, 0, 12);
    c->SetViewUp(0, 1, 0);
    lastW_ = 0;  // parallel scale is fitted in updateScene
  } else {
    c->ParallelProjectionOff();
    c->SetViewAngle(35);
    c->SetFocalPoint(0, 0.1, 0);
    c->SetPosition(0, -5.2, 4.6);
    c->SetViewUp(0, 0, 1);
  }
  ren_->ResetCameraClippingRange();
  regionsDirty_ = markersDirty_ = true;
}

void Field3DView::orbit(double dx, double dy) {
  if (topDown_)
    pan(dx, dy);
  else
    VtkTextureView::orbit(dx, dy);
}

void Field3DView::updateScene(int w, int h) {
  if (topDown_ && (w != lastW_ || h != lastH_)) {
    const double halfX = world_.field.length / 2 + world_.field.border + 0.6;
    const double halfY = world_.field.width / 2 + world_.field.border + 0.6;
    const double aspect = static_cast<double>(w) / std::max(h, 1);
    camera()->SetParallelScale(std::max(halfY, halfX / aspect));
  }
  lastW_ = w;
  lastH_ = h;
  double pos[3];
  camera()->GetPosition(pos);
  const Eigen::Vector3d eye(pos);
  // The regions face the eye (billboards, the target's outline): a moved camera rebuilds them.
  if (regionsDirty_ || (eye - lastEye_).norm() > 1e-6) rebuildRegions(eye);
  if (markersDirty_) rebuildMarkers();
  lastEye_ = eye;
  ren_->ResetCameraClippingRange(-5, 5, -4, 4, -0.1, 2.5);
}

void Field3DView::rebuildRegions(const Eigen::Vector3d& eye) {
  regionsDirty_ = false;
  markersDirty_ = true;  // they start with the target region's outline
  targetLines_.clear();
  std::vector<char> hot(world_.objects.size(), 0);
  for (int i : overlay_.highlighted)
    if (i >= 0 && i < static_cast<int>(hot.size())) hot[i] = 1;

  ColoredGeometry regions, outlines;
  const auto placed = world_.placedRegions();
  for (int ri = 0; ri < static_cast<int>(placed.size()); ++ri) {
    const PlacedRegion& r = placed[ri];
    const auto corners = regionCorners(r, eye);
    std::vector<Eigen::Vector3d> quad(corners.begin(), corners.end());
    const bool isColor = overlay_.selectedColor >= 0 && r.colorIndex == overlay_.selectedColor;
    const bool isTarget = ri == overlay_.targetRegion;
    std::vector<Eigen::Vector3d> footprint;
    Rgb c{128, 128, 128};
    if (r.colorIndex >= 0 && r.colorIndex < static_cast<int>(world_.colors.size()))
      c = world_.colors[r.colorIndex].display;
    const bool isHot = r.objectIndex >= 0 && r.objectIndex < static_cast<int>(hot.size()) && hot[r.objectIndex];
    if (isHot) c = tint(c, kRed, 0.55);
    // A selected color: its regions outlined (below), every other region dimmed.
    if (overlay_.selectedColor >= 0 && !isColor) c = tint(c, kGround, 0.6);
    if (isTarget) c = tint(c, kTarget, 0.3);  // the planner's candidate region
    regions.polygon(quad, c);
    if (topDown_ && std::abs(r.normal.z()) < 0.5 && r.objectIndex >= 0 &&
        world_.objects[r.objectIndex].kind != ObjectKind::Border) {
      // Vertical regions are edge-on from above: draw their ground footprint.
      Eigen::Vector3d n(r.normal.x(), r.normal.y(), 0);
      if (r.billboard || n.norm() < 1e-6) {
        const Eigen::Vector3d d = eye - r.center;
        n = Eigen::Vector3d(d.x(), d.y(), 0);
        if (n.norm() < 1e-6) n = Eigen::Vector3d(1, 0, 0);
      }
      n.normalize();
      const Eigen::Vector3d along(-n.y(), n.x(), 0);
      const double half = r.billboard ? std::max(r.width, 0.08) / 2 : r.width / 2;
      const double depth = r.billboard ? half : 0.05;
      const Eigen::Vector3d c0(r.center.x(), r.center.y(), 0.004 + 0.001 * r.regionIndex);
      footprint = {c0 - along * half - n * depth, c0 + along * half - n * depth, c0 + along * half + n * depth,
                   c0 - along * half + n * depth};
      regions.polygon(footprint, c);
    }
    if (isHot)
      outlines.polyline(quad, kRed, true);
    else if (r.objectIndex == overlay_.selected)
      outlines.polyline(quad, kSelected, true);
    else if (isColor)
      outlines.polyline(quad, kSelectedColor, true);
    if (isColor && !footprint.empty()) outlines.polyline(footprint, kSelectedColor, true);
    if (isTarget) {
      // Candidate region: magenta outline just in front of the quad (towards the eye);
      // the fill is tinted (above) and so is its footprint from above.
      Eigen::Vector3d toEye = eye - r.center;
      Eigen::Vector3d n = r.normal;
      if (r.billboard || n.norm() < 1e-9) n = toEye;
      n.normalize();
      if (n.dot(toEye) < 0) n = -n;
      std::vector<Eigen::Vector3d> front;
      for (const auto& p : quad) front.push_back(p + n * 0.006);
      targetLines_.push_back(std::move(front));
      if (!footprint.empty()) {
        std::vector<Eigen::Vector3d> fp;
        for (const auto& p : footprint) fp.push_back(p + Eigen::Vector3d(0, 0, 0.004));
        targetLines_.push_back(std::move(fp));
      }
    }
  }
  // Footprint marker for highlighted / selected objects (visible from above too).
  for (int i = 0; i < static_cast<int>(world_.objects.size()); ++i) {
    if (!hot[i] && i != overlay_.selected) continue;
    const Pose2& p = world_.objects[i].pose;
    std::vector<Eigen::Vector3d> ring;
    for (int k = 0; k < 24; ++k) {
      const double a = 2 * M_PI * k / 24;
      ring.push_back(ground(p.x + 0.3 * std::cos(a), p.y + 0.3 * std::sin(a), 0.006));
    }
    outlines.polyline(ring, hot[i] ? kRed : kSelected, true);
  }
  regions.assign(regions_);
  outlines.assign(outlines_);
}

void Field3DView::rebuildMarkers() {
  markersDirty_ = false;
  ColoredGeometry ov, parts;
  for (const auto& l : targetLines_) ov.polyline(l, kTarget, true);
  auto lifted = [](double x, double y) { return ground(x, y, 0.02); };
  if (overlay_.path.size() >= 2) {
    std::vector<Eigen::Vector3d> pl;
    for (const auto& p : overlay_.path) pl.push_back(lifted(p.x(), p.y()));
    ov.polyline(pl, kPath);
  }
  if (overlay_.trajectory.size() >= 2) {
    std::vector<Eigen::Vector3d> pl;
    for (const auto& p : overlay_.trajectory) pl.push_back(lifted(p.x, p.y));
    ov.polyline(pl, kTrajectory);
  }
  if (overlay_.target) poseMarker(ov, *overlay_.target, kTarget, 0.3, 0.2, false);
  if (overlay_.robotTruth) poseMarker(ov, *overlay_.robotTruth, kRobotTruth, 0.3, 0.2, false);
  poseMarker(ov, overlay_.robot.value_or(world_.start), kRobot, 0.3, 0.2, true);
  // The bootstrap's pose modes: a larger outlined prism in a ring, so the chosen one still
  // shows around the estimate's solid marker (their labels are drawn by the panel, modeLabels()).
  for (const auto& m : overlay_.modes) {
    const Rgb c = modeColor(m);
    poseMarker(ov, m.pose, c, 0.45, 0.32, false);
    std::vector<Eigen::Vector3d> ring;
    for (int k = 0; k < 32; ++k)
      ring.push_back(
          ground(m.pose.x + 0.34 * std::cos(k * 2 * kPi / 32), m.pose.y + 0.34 * std::sin(k * 2 * kPi / 32), 0.025));
    ov.polyline(ring, c, true);
  }
  for (const auto& p : overlay_.particles) parts.vertex(ground(p.x, p.y, 0.03), kParticle);
  ov.assign(overlayGeom_);
  parts.assign(particles_);
}

Eigen::Vector2d Field3DView::imageToGround(ImVec2 p) const {
  ren_->SetDisplayPoint(p.x, height() - p.y, 0);
  ren_->DisplayToWorld();
  double w[4];
  ren_->GetWorldPoint(w);
  if (w[3] != 0) return {w[0] / w[3], w[1] / w[3]};
  return {w[0], w[1]};
}

std::vector<Field3DView::ModeLabel> Field3DView::modeLabels() const {
  std::vector<ModeLabel> out;
  if (width() <= 0 || height() <= 0) return out;
  for (const auto& m : overlay_.modes) {
    ren_->SetWorldPoint(m.pose.x, m.pose.y, 0.35, 1.0);
    ren_->WorldToDisplay();
    double d[3];
    ren_->GetDisplayPoint(d);
    if (d[2] < 0 || d[2] > 1) continue;  // behind the camera or clipped
    const ImVec2 at(static_cast<float>(d[0]), static_cast<float>(height() - d[1]));
    if (at.x < 0 || at.y < 0 || at.x >= width() || at.y >= height()) continue;
    out.push_back({at, m.label, modeColor(m)});
  }
  return out;
}

std::optional<Eigen::Vector2d> Field3DView::groundAt(ImVec2 p) const {
  if (width() <= 0 || height() <= 0) return std::nullopt;
  auto unproject = [&](double depth) {
    ren_->SetDisplayPoint(p.x, height() - p.y, depth);
    ren_->DisplayToWorld();
    double w[4];
    ren_->GetWorldPoint(w);
    const double h = w[3] != 0 ? w[3] : 1;
    return Eigen::Vector3d(w[0] / h, w[1] / h, w[2] / h);
  };
  const Eigen::Vector3d a = unproject(0), b = unproject(1);
  const double dz = b.z() - a.z();
  if (std::abs(dz) < 1e-12) return std::nullopt;
  const double t = -a.z() / dz;
  if (t < 0) return std::nullopt;
  const Eigen::Vector3d g = a + t * (b - a);
  return Eigen::Vector2d(g.x(), g.y());
}

int Field3DView::pickObject(const Eigen::Vector2d& g) const {
  int best = -1;
  double bestD = 0.3;
  for (int i = 0; i < static_cast<int>(world_.objects.size()); ++i) {
    const WorldObject& o = world_.objects[i];
    if (o.kind == ObjectKind::Carpet || o.kind == ObjectKind::Line || o.kind == ObjectKind::Border) continue;
    const double d = (Eigen::Vector2d(o.pose.x, o.pose.y) - g).norm();
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  return best;
}

bool Field3DView::handleMouse(ImVec2 pos, ImVec2 /*size*/) {
  if (!topDown_ || !dragEnabled_) return false;
  const Eigen::Vector2d g = imageToGround(pos);
  if (dragObject_ < 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    const int hit = pickObject(g);
    if (hit >= 0) {
      dragObject_ = hit;
      const Pose2& p = world_.objects[hit].pose;
      dragOffset_ = Eigen::Vector2d(p.x, p.y) - g;
      pendingDrag_ = Drag{Drag::Phase::Begin, hit, g + dragOffset_};
    }
    return hit >= 0;
  }
  if (dragObject_ >= 0) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      pendingDrag_ = Drag{Drag::Phase::Move, dragObject_, g + dragOffset_};
    } else {
      pendingDrag_ = Drag{Drag::Phase::End, dragObject_, g + dragOffset_};
      dragObject_ = -1;
    }
    return true;
  }
  return false;
}

std::optional<Field3DView::Drag> Field3DView::takeDrag() {
  auto d = pendingDrag_;
  pendingDrag_.reset();
  return d;
}

}  // namespace cp::views
