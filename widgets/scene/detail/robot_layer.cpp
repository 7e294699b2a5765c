#include "scene/detail/robot_layer.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "geometry/angle.h"
#include "scene/detail/glyph_shapes.h"

namespace pfslam::detail {

RobotLayer::RobotLayer(double z) : z_(z) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(makeDart());
  actor_->SetMapper(mapper);
  actor_->GetProperty()->LightingOff();
  actor_->GetProperty()->SetEdgeColor(0.0, 0.0, 0.0);
  actor_->VisibilityOff();
}

RobotLayer::~RobotLayer() = default;

void RobotLayer::addTo(vtkRenderer* renderer) {
  renderer->AddActor(actor_);
}

void RobotLayer::set(const Pose2* pose) {
  hasPose_ = pose != nullptr;
  if (pose) {
    actor_->SetPosition(pose->x, pose->y, z_);
    actor_->SetOrientation(0.0, 0.0, radToDeg(pose->theta));
  }
  actor_->SetVisibility(visible_ && hasPose_);
}

void RobotLayer::setStyle(const Rgb& colour, double lengthMetres, bool visible) {
  visible_ = visible;
  actor_->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor_->SetScale(lengthMetres, lengthMetres, 1.0);
  actor_->SetVisibility(visible_ && hasPose_);
}

}  // namespace pfslam::detail
