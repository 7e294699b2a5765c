#pragma once
// The current scan's end points (world frame) as round points.
#include <vector>

#include <vtkNew.h>
#include <Eigen/Core>

#include "scene/map_scene.h"
#include "scene/scene_options.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace pfslam::detail {

class ScanLayer {
 public:
  explicit ScanLayer(double z);
  ~ScanLayer();
  void addTo(vtkRenderer* renderer);
  void set(const std::vector<Eigen::Vector2f>& points);
  void setStyle(const Rgb& colour, double pointPixels, bool visible);
  Bounds2 bounds() const { return bounds_; }

 private:
  double z_;
  bool visible_ = true;
  Bounds2 bounds_;
  vtkNew<vtkPolyData> polyData_;
  vtkNew<vtkActor> actor_;
};

}  // namespace pfslam::detail
