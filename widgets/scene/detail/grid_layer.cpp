#include "scene/detail/grid_layer.h"

#include <algorithm>

#include <vtkFloatArray.h>
#include <vtkImageActor.h>
#include <vtkImageData.h>
#include <vtkImageProperty.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>

#include "scene/detail/colour_maps.h"

namespace pfslam::detail {

GridLayer::GridLayer() : probabilityLut_(makeProbabilityLut()) {
  actor_->SetInputData(image_);
  actor_->GetProperty()->SetInterpolationTypeToNearest();
  actor_->GetProperty()->UseLookupTableScalarRangeOn();
  actor_->GetProperty()->SetLookupTable(probabilityLut_);
  actor_->VisibilityOff();
}

GridLayer::~GridLayer() = default;

void GridLayer::addTo(vtkRenderer* renderer) {
  renderer->AddViewProp(actor_);
}

void GridLayer::set(const std::shared_ptr<const GridImage>& grid) {
  if (grid == grid_) return;
  grid_ = grid;
  unobserved_ = false;
  dense_.clear();
  const std::size_t cells = grid_ ? static_cast<std::size_t>(std::max(0, grid_->width)) *
                                        static_cast<std::size_t>(std::max(0, grid_->height))
                                  : 0;
  if (grid_ && grid_->tiled() &&
      grid_->tiles.size() == static_cast<std::size_t>(grid_->tilesX) * grid_->tilesY)
    dense_ = grid_->dense();
  static const std::vector<float> kNone;
  const std::vector<float>& logOdds = !grid_ ? kNone : (grid_->tiled() ? dense_ : grid_->logOdds);
  if (!grid_ || cells == 0 || logOdds.size() != cells) {
    grid_.reset();
    dense_.clear();
    actor_->VisibilityOff();
    return;
  }
  // Point data at cell centres: VTK images put samples on points, GridImage's origin is
  // the corner of cell (0, 0).
  const double r = grid_->resolution;
  image_->SetDimensions(grid_->width, grid_->height, 1);
  image_->SetSpacing(r, r, 1.0);
  image_->SetOrigin(grid_->originX + 0.5 * r, grid_->originY + 0.5 * r, 0.0);
  vtkNew<vtkFloatArray> values;
  values->SetName("logOdds");
  // save = 1: VTK never frees or writes this memory; grid_ keeps it alive.
  values->SetArray(const_cast<float*>(logOdds.data()), static_cast<vtkIdType>(logOdds.size()), 1);
  image_->GetPointData()->SetScalars(values);
  image_->Modified();
  applyStyle();
  unobserved_ = std::all_of(logOdds.begin(), logOdds.end(), [](float v) { return v == 0.0f; });
  actor_->SetVisibility(visible_ && !unobserved_);
}

void GridLayer::apply(const SceneOptions& options) {
  style_ = options.gridStyle;
  visible_ = options.showGrid;
  occupiedOverride_ = options.occupiedThreshold;
  freeOverride_ = options.freeThreshold;
  applyStyle();
  actor_->SetVisibility(visible_ && grid_ != nullptr && !unobserved_);
}

void GridLayer::applyStyle() {
  vtkLookupTable* lut = probabilityLut_;
  if (style_ == GridStyle::Thresholded && grid_) {
    const double freeP = freeOverride_ >= 0.0 ? freeOverride_ : grid_->freeThreshold;
    const double occupiedP =
        occupiedOverride_ >= 0.0 ? occupiedOverride_ : grid_->occupiedThreshold;
    if (!thresholdLut_ || thresholdFree_ != freeP || thresholdOccupied_ != occupiedP) {
      thresholdFree_ = freeP;
      thresholdOccupied_ = occupiedP;
      thresholdLut_ = makeThresholdLut(thresholdFree_, thresholdOccupied_);
    }
    lut = thresholdLut_;
  }
  if (actor_->GetProperty()->GetLookupTable() != lut) actor_->GetProperty()->SetLookupTable(lut);
}

Bounds2 GridLayer::bounds() const {
  // Extent of the observed cells (log-odds != 0); the whole grid when none is.
  Bounds2 b;
  if (!grid_) return b;
  int c0 = grid_->width, c1 = -1, r0 = grid_->height, r1 = -1;
  for (int row = 0; row < grid_->height; ++row) {
    for (int col = 0; col < grid_->width; ++col) {
      if (grid_->at(col, row) == 0.0f) continue;
      c0 = std::min(c0, col);
      c1 = std::max(c1, col);
      r0 = std::min(r0, row);
      r1 = std::max(r1, row);
    }
  }
  if (c1 < 0) c0 = 0, c1 = grid_->width - 1, r0 = 0, r1 = grid_->height - 1;
  const double r = grid_->resolution;
  b.include(grid_->originX + c0 * r, grid_->originY + r0 * r);
  b.include(grid_->originX + (c1 + 1) * r, grid_->originY + (r1 + 1) * r);
  return b;
}

}  // namespace pfslam::detail
