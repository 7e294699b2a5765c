#pragma once
// A trajectory drawn as one polyline at a fixed height z (metres) above the grid,
// simplified for display (Douglas–Peucker, kSimplifyTolerance); bounds() covers every
// pose.
#include <array>
#include <vector>

#include <vtkNew.h>

#include "geometry/pose2.h"
#include "scene/map_scene.h"
#include "scene/scene_options.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

namespace pfslam::detail {

class PolylineLayer {
 public:
  // Largest distance, metres, between a drawn pose and the line that replaces it: a
  // eighth of a pixel when a 40 m map fills 1000 pixels (one pixel at 8× zoom).
  static constexpr double kSimplifyTolerance = 0.005;
  // Positions drawn after simplification, metres (for tests).
  std::vector<std::array<double, 2>> drawnPoints() const;

  explicit PolylineLayer(double z);
  ~PolylineLayer();
  void addTo(vtkRenderer* renderer);
  void set(const std::vector<TimedPose>& poses);
  void setStyle(const Rgb& colour, double widthPixels, bool visible);
  Bounds2 bounds() const { return bounds_; }
  bool hasData() const { return !bounds_.empty(); }

 private:
  double z_;
  bool visible_ = true;
  Bounds2 bounds_;
  vtkNew<vtkPolyData> polyData_;
  vtkNew<vtkActor> actor_;
};

}  // namespace pfslam::detail
