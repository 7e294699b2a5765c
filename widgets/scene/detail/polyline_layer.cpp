#include "scene/detail/polyline_layer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace pfslam::detail {

PolylineLayer::PolylineLayer(double z) : z_(z) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(polyData_);
  mapper->ScalarVisibilityOff();
  actor_->SetMapper(mapper);
  actor_->GetProperty()->LightingOff();
  actor_->VisibilityOff();
}

PolylineLayer::~PolylineLayer() = default;

void PolylineLayer::addTo(vtkRenderer* renderer) {
  renderer->AddActor(actor_);
}

void PolylineLayer::set(const std::vector<TimedPose>& poses) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(poses.size()));
  bounds_ = Bounds2{};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    points->SetPoint(static_cast<vtkIdType>(i), poses[i].pose.x, poses[i].pose.y, z_);
    bounds_.include(poses[i].pose.x, poses[i].pose.y);
  }
  vtkNew<vtkCellArray> lines;
  if (poses.size() >= 2) {
    lines->InsertNextCell(static_cast<vtkIdType>(poses.size()));
    for (std::size_t i = 0; i < poses.size(); ++i)
      lines->InsertCellPoint(static_cast<vtkIdType>(i));
  }
  polyData_->SetPoints(points);
  polyData_->SetLines(lines);
  polyData_->Modified();
  actor_->SetVisibility(visible_ && poses.size() >= 2);
}

void PolylineLayer::setStyle(const Rgb& colour, double widthPixels, bool visible) {
  visible_ = visible;
  actor_->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor_->GetProperty()->SetLineWidth(static_cast<float>(widthPixels));
  actor_->SetVisibility(visible_ && polyData_->GetNumberOfPoints() >= 2);
}

}  // namespace pfslam::detail
