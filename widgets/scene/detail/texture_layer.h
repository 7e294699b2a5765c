#pragma once
// The texture map (floor colours) as an RGBA image over the grid: observed cells get
// the layer opacity, unobserved ones are transparent.
#include <memory>

#include <vtkNew.h>

#include "scene/map_scene.h"
#include "slam/snapshot.h"

class vtkImageActor;
class vtkImageData;
class vtkRenderer;

namespace pfslam::detail {

class TextureLayer {
 public:
  explicit TextureLayer(double z);
  ~TextureLayer();
  void addTo(vtkRenderer* renderer);
  // Converts BGR + observed mask to RGBA only when `texture` is a new pointer.
  void set(const std::shared_ptr<const TextureImage>& texture);
  void setStyle(double opacity, bool visible);
  Bounds2 bounds() const;

 private:
  double z_;
  bool visible_ = true;
  std::shared_ptr<const TextureImage> texture_;
  vtkNew<vtkImageData> image_;
  vtkNew<vtkImageActor> actor_;
};

}  // namespace pfslam::detail
