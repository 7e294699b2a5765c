#pragma once
// A scale bar in the bottom-left corner: a bar whose length is a round number of
// metres (1, 2 or 5 × 10^k) close to a fifth of the viewport width, labelled with
// its length. Recomputed from the camera before every render (zoom changes it).
#include <vtkNew.h>

#include "scene/scene_options.h"

class vtkActor2D;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace pfslam::detail {

// The round length (metres) for a bar of about `targetMetres`: 1, 2 or 5 × 10^k, not
// above targetMetres (except below 1 mm).
double niceScaleLength(double targetMetres);
// "5 m", "200 mm", "1.5 km"-style label for a length in metres.
std::string scaleLabel(double metres);

class ScaleBar {
 public:
  ScaleBar();
  ~ScaleBar();
  void addTo(vtkRenderer* renderer);
  void apply(const SceneOptions& options);
  // Recomputes the bar for the renderer's current camera and viewport size.
  void refresh(vtkRenderer* renderer);
  double lengthMetres() const { return lengthMetres_; }

 private:
  bool visible_ = true;
  int fontSize_ = 16;
  double lengthMetres_ = 0.0;
  vtkNew<vtkPolyData> bar_;
  vtkNew<vtkPolyData> box_;
  vtkNew<vtkActor2D> barActor_;
  vtkNew<vtkActor2D> boxActor_;
  vtkNew<vtkTextActor> label_;
};

}  // namespace pfslam::detail
