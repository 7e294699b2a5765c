#pragma once
// The occupancy grid as an image actor. A dense GridImage's log-odds array is handed to
// VTK without a copy (the layer keeps the shared_ptr alive), a tiled one's dense form is
// made once per grid shown (GridImage::dense); the grey levels come
// from a lookup table on the image property, so switching between the probability
// and thresholded views recomputes nothing.
#include <memory>
#include <vector>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "scene/map_scene.h"
#include "scene/scene_options.h"
#include "slam/snapshot.h"

class vtkImageActor;
class vtkImageData;
class vtkLookupTable;
class vtkRenderer;

namespace pfslam::detail {

class GridLayer {
 public:
  GridLayer();
  ~GridLayer();
  void addTo(vtkRenderer* renderer);
  // Cheap when `grid` is the pointer already shown.
  void set(const std::shared_ptr<const GridImage>& grid);
  void apply(const SceneOptions& options);
  Bounds2 bounds() const;
  const GridImage* grid() const { return grid_.get(); }
  // True when the grid shown has no observed cell (every log-odds 0): it is not drawn
  // (dead reckoning alone, or before the first scan), so no grey square stands for it.
  bool unobserved() const { return unobserved_; }

 private:
  void applyStyle();

  std::shared_ptr<const GridImage> grid_;
  std::vector<float> dense_;  // the tiled grid_'s cells, row-major (empty for a dense one)
  vtkNew<vtkImageData> image_;
  vtkNew<vtkImageActor> actor_;
  vtkSmartPointer<vtkLookupTable> probabilityLut_;
  vtkSmartPointer<vtkLookupTable> thresholdLut_;
  double thresholdFree_ = -1.0, thresholdOccupied_ = -1.0;
  double freeOverride_ = -1.0, occupiedOverride_ = -1.0;  // SceneOptions' thresholds
  GridStyle style_ = GridStyle::Probability;
  bool visible_ = true;
  bool unobserved_ = false;
};

}  // namespace pfslam::detail
