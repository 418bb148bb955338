#include "chromaplan/views/vtk/vtk_geometry.hpp"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

namespace cp::views {

ColoredGeometry::ColoredGeometry()
    : pts_(vtkSmartPointer<vtkPoints>::New()),
      polys_(vtkSmartPointer<vtkCellArray>::New()),
      lines_(vtkSmartPointer<vtkCellArray>::New()),
      verts_(vtkSmartPointer<vtkCellArray>::New()) {
  pts_->SetDataTypeToDouble();
}

vtkIdType ColoredGeometry::add(const Eigen::Vector3d& p) {
  return pts_->InsertNextPoint(p.x(), p.y(), p.z());
}

void ColoredGeometry::polygon(const std::vector<Eigen::Vector3d>& pts, const Rgb& c) {
  if (pts.size() < 3) return;
  polys_->InsertNextCell(static_cast<vtkIdType>(pts.size()));
  for (const auto& p : pts) polys_->InsertCellPoint(add(p));
  polyColors_.push_back(c);
}

void ColoredGeometry::polyline(const std::vector<Eigen::Vector3d>& pts, const Rgb& c, bool closed) {
  if (pts.size() < 2) return;
  const vtkIdType n = static_cast<vtkIdType>(pts.size()) + (closed ? 1 : 0);
  lines_->InsertNextCell(n);
  const vtkIdType first = add(pts[0]);
  lines_->InsertCellPoint(first);
  for (size_t i = 1; i < pts.size(); ++i) lines_->InsertCellPoint(add(pts[i]));
  if (closed) lines_->InsertCellPoint(first);
  lineColors_.push_back(c);
}

void ColoredGeometry::vertex(const Eigen::Vector3d& p, const Rgb& c) {
  verts_->InsertNextCell(1);
  verts_->InsertCellPoint(add(p));
  vertColors_.push_back(c);
}

void ColoredGeometry::assign(vtkPolyData* out) const {
  auto pts = vtkSmartPointer<vtkPoints>::New();
  pts->DeepCopy(pts_);
  out->Initialize();
  out->SetPoints(pts);
  auto copy = [](vtkCellArray* a) {
    auto c = vtkSmartPointer<vtkCellArray>::New();
    c->DeepCopy(a);
    return c;
  };
  out->SetVerts(copy(verts_));
  out->SetLines(copy(lines_));
  out->SetPolys(copy(polys_));
  // VTK orders cell data verts, lines, polys (then strips).
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  colors->SetName("colors");
  for (const auto* list : {&vertColors_, &lineColors_, &polyColors_})
    for (const Rgb& c : *list) colors->InsertNextTypedTuple(c.data());
  out->GetCellData()->SetScalars(colors);
  out->Modified();
}

vtkSmartPointer<vtkActor> makeFlatActor(vtkPolyData* pd) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(pd);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  return actor;
}

}  // namespace cp::views
