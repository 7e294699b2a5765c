#include "scene/detail/scan_layer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace pfslam::detail {

ScanLayer::ScanLayer(double z) : z_(z) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(polyData_);
  mapper->ScalarVisibilityOff();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->LightingOff();
  actor_->VisibilityOff();
}

ScanLayer::~ScanLayer() = default;

void ScanLayer::addTo(vtkRenderer* renderer) {
  renderer->AddActor(actor_);
}

void ScanLayer::set(const std::vector<Eigen::Vector2f>& points) {
  vtkNew<vtkPoints> pts;
  pts->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell(static_cast<vtkIdType>(points.size()));
  bounds_ = Bounds2{};
  for (std::size_t i = 0; i < points.size(); ++i) {
    pts->SetPoint(static_cast<vtkIdType>(i), points[i].x(), points[i].y(), z_);
    verts->InsertCellPoint(static_cast<vtkIdType>(i));
    bounds_.include(points[i].x(), points[i].y());
  }
  polyData_->SetPoints(pts);
  polyData_->SetVerts(verts);
  polyData_->Modified();
  actor_->SetVisibility(visible_ && !points.empty());
}

void ScanLayer::setStyle(const Rgb& colour, double pointPixels, bool visible) {
  visible_ = visible;
  actor_->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor_->GetProperty()->SetPointSize(static_cast<float>(pointPixels));
  actor_->GetProperty()->RenderPointsAsSpheresOn();
  actor_->SetVisibility(visible_ && polyData_->GetNumberOfPoints() > 0);
}

}  // namespace pfslam::detail
