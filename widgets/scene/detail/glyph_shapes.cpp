#include "scene/detail/glyph_shapes.h"

#include <array>
#include <initializer_list>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace pfslam::detail {
namespace {

vtkSmartPointer<vtkPolyData> polygon(std::initializer_list<std::array<double, 2>> corners) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell(static_cast<vtkIdType>(corners.size()));
  for (const auto& c : corners) polys->InsertCellPoint(points->InsertNextPoint(c[0], c[1], 0.0));
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

}  // namespace

vtkSmartPointer<vtkPolyData> makeDart() {
  // Two triangles (tip, left wing, notch) and (tip, notch, right wing): a concave
  // polygon split so that every renderer fills it correctly.
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.625, 0.0, 0.0);       // tip
  points->InsertNextPoint(-0.375, 0.3125, 0.0);   // left wing
  points->InsertNextPoint(-0.15, 0.0, 0.0);       // notch
  points->InsertNextPoint(-0.375, -0.3125, 0.0);  // right wing
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = {0, 1, 2};
  const vtkIdType b[3] = {0, 2, 3};
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

// Legend symbols are centred on the origin: vtkLegendBoxActor scales a symbol by its
// bounds but places its origin (not its bounds) at the entry's symbol centre.
vtkSmartPointer<vtkPolyData> makeLineSymbol() {
  // A thick bar reads better than a hairline in the legend box.
  return polygon({{{-0.5, -0.1}}, {{0.5, -0.1}}, {{0.5, 0.1}}, {{-0.5, 0.1}}});
}

vtkSmartPointer<vtkPolyData> makeDotSymbol() {
  return polygon({{{-0.15, -0.2}}, {{0.15, -0.2}}, {{0.15, 0.2}}, {{-0.15, 0.2}}});
}

}  // namespace pfslam::detail
