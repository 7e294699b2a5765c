#pragma once
// The robot as an oriented dart at its estimated pose.
#include <vtkNew.h>

#include "geometry/pose2.h"
#include "scene/scene_options.h"

class vtkActor;
class vtkRenderer;

namespace pfslam::detail {

class RobotLayer {
 public:
  explicit RobotLayer(double z);
  ~RobotLayer();
  void addTo(vtkRenderer* renderer);
  void set(const Pose2* pose);  // null hides the robot
  void setStyle(const Rgb& colour, double lengthMetres, bool visible);

 private:
  double z_;
  bool visible_ = true;
  bool hasPose_ = false;
  vtkNew<vtkActor> actor_;
};

}  // namespace pfslam::detail
