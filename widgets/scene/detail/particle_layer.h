#pragma once
// Particles as darts (position and heading) coloured by normalised weight through the
// viridis map, with a scalar bar for the weight scale.
#include <vector>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "geometry/pose2.h"
#include "scene/map_scene.h"
#include "scene/scene_options.h"

class vtkActor;
class vtkGlyph3DMapper;
class vtkLookupTable;
class vtkPolyData;
class vtkRenderer;
class vtkScalarBarActor;

namespace pfslam::detail {

class ParticleLayer {
 public:
  explicit ParticleLayer(double z);
  ~ParticleLayer();
  void addTo(vtkRenderer* renderer);
  // `weights` may be empty (uniform) or the same length as `particles`.
  void set(const std::vector<Pose2>& particles, const std::vector<double>& weights);
  void apply(const SceneOptions& options);
  Bounds2 bounds() const { return bounds_; }
  // True when a cloud is drawn (visible, at least two particles); its colour range
  // (relative weight w·N) in lo, hi.
  bool cloudShown(double& lo, double& hi) const;

 private:
  void updateVisibility();

  double z_;
  bool visible_ = true;
  bool barVisible_ = true;
  Bounds2 bounds_;
  vtkNew<vtkPolyData> polyData_;
  vtkNew<vtkGlyph3DMapper> mapper_;
  vtkNew<vtkActor> actor_;
  vtkSmartPointer<vtkLookupTable> lut_;
  vtkNew<vtkScalarBarActor> scalarBar_;
};

}  // namespace pfslam::detail
