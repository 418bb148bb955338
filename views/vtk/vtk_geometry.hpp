// Small helpers to build colored vtkPolyData (cell colors, RGB unsigned char).
#pragma once

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Core>
#include <initializer_list>
#include <vector>

#include "chromaplan/views/view_data.hpp"

namespace cp::views {

class ColoredGeometry {
 public:
  ColoredGeometry();
  void polygon(const std::vector<Eigen::Vector3d>& pts, const Rgb& c);
  void polyline(const std::vector<Eigen::Vector3d>& pts, const Rgb& c, bool closed = false);
  void vertex(const Eigen::Vector3d& p, const Rgb& c);
  // Fills `out` (points, cells and cell colors replaced).
  void assign(vtkPolyData* out) const;

 private:
  vtkIdType add(const Eigen::Vector3d& p);
  vtkSmartPointer<vtkPoints> pts_;
  vtkSmartPointer<vtkCellArray> polys_, lines_, verts_;
  std::vector<Rgb> polyColors_, lineColors_, vertColors_;
};

// An actor drawing cell colors as-is (no lighting): label colors stay exact.
vtkSmartPointer<vtkActor> makeFlatActor(vtkPolyData* pd);

}  // namespace cp::views
