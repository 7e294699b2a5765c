#pragma once
// The legend box in the top-left corner: one entry per visible layer with data,
// sized in pixels from the font size so that it stays readable at any window size.
#include <string>
#include <vector>

#include <vtkNew.h>

#include "scene/legend_entry.h"
#include "scene/scene_options.h"

class vtkLegendBoxActor;
class vtkRenderer;

namespace pfslam::detail {

using pfslam::LegendEntry;
using pfslam::LegendSymbol;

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
  // Entries of `entries` as symbols with their colour (vtkLegendBoxActor::SetEntry), for
  // any legend box (the figure legend uses it too).
  static void fill(vtkLegendBoxActor* actor, const std::vector<LegendEntry>& entries,
                   const Rgb& textColour);

 private:
  bool visible_ = true;
  int fontSize_ = 16;
  Rgb textColour_{0.1, 0.1, 0.1};
  std::vector<LegendEntry> entries_;
  vtkNew<vtkLegendBoxActor> actor_;
};

}  // namespace pfslam::detail
