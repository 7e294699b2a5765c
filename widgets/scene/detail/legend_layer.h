#pragma once
// The legend box in the top-left corner: one entry per visible layer with data,
// sized in pixels from the font size so that it stays readable at any window size.
#include <string>
#include <vector>

#include <vtkNew.h>

#include "scene/scene_options.h"

class vtkLegendBoxActor;
class vtkRenderer;

namespace pfslam::detail {

enum class LegendSymbol { Line, Dot, Dart };

struct LegendEntry {
  std::string label;
  LegendSymbol symbol = LegendSymbol::Line;
  Rgb colour{0.0, 0.0, 0.0};
};

class LegendLayer {
 public:
  LegendLayer();
  ~LegendLayer();
  void addTo(vtkRenderer* renderer);
  void apply(const SceneOptions& options);
  void setEntries(const std::vector<LegendEntry>& entries);
  const std::vector<LegendEntry>& entries() const { return entries_; }
  // Places the box for the renderer's current viewport size, `topPixels` below the top.
  void refresh(vtkRenderer* renderer, double topPixels);

 private:
  bool visible_ = true;
  int fontSize_ = 16;
  Rgb textColour_{0.1, 0.1, 0.1};
  std::vector<LegendEntry> entries_;
  vtkNew<vtkLegendBoxActor> actor_;
};

}  // namespace pfslam::detail
