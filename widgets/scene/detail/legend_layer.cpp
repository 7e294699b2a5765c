#include "scene/detail/legend_layer.h"

#include <algorithm>

#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkLegendBoxActor.h>
#include <vtkPolyData.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include "scene/detail/glyph_shapes.h"

namespace pfslam::detail {

LegendLayer::LegendLayer() {
  actor_->BorderOn();
  actor_->UseBackgroundOn();
  actor_->SetBackgroundColor(1.0, 1.0, 1.0);
  actor_->SetBackgroundOpacity(0.85);
  actor_->LockBorderOn();
  // Symbols carry their colour as cell scalars; the entry colour then only sets the
  // (dark) text colour.
  actor_->ScalarVisibilityOn();
  actor_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  actor_->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  actor_->VisibilityOff();
}

LegendLayer::~LegendLayer() = default;

void LegendLayer::addTo(vtkRenderer* renderer) {
  renderer->AddViewProp(actor_);
}

void LegendLayer::apply(const SceneOptions& options) {
  visible_ = options.showLegend;
  fontSize_ = options.fontSize;
  textColour_ = options.palette.text;
  vtkTextProperty* text = actor_->GetEntryTextProperty();
  text->SetColor(options.palette.text[0], options.palette.text[1], options.palette.text[2]);
  text->SetFontSize(fontSize_);
  text->BoldOff();
  text->ItalicOff();
  text->ShadowOff();
  actor_->GetProperty()->SetColor(0.3, 0.3, 0.3);  // border
  actor_->SetVisibility(visible_ && !entries_.empty());
}

void LegendLayer::setEntries(const std::vector<LegendEntry>& entries) {
  bool same = entries.size() == entries_.size();
  for (std::size_t i = 0; same && i < entries.size(); ++i)
    same = entries[i].label == entries_[i].label && entries[i].colour == entries_[i].colour &&
           entries[i].symbol == entries_[i].symbol;
  if (same) return;
  entries_ = entries;
  fill(actor_, entries_, textColour_);
  actor_->SetVisibility(visible_ && !entries_.empty());
}

void LegendLayer::fill(vtkLegendBoxActor* actor, const std::vector<LegendEntry>& entries,
                       const Rgb& textColour) {
  actor->SetNumberOfEntries(static_cast<int>(entries.size()));
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    vtkSmartPointer<vtkPolyData> symbol = e.symbol == LegendSymbol::Line  ? makeLineSymbol()
                                          : e.symbol == LegendSymbol::Dot ? makeDotSymbol()
                                                                          : makeDart();
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    const unsigned char rgb[3] = {static_cast<unsigned char>(255 * e.colour[0]),
                                  static_cast<unsigned char>(255 * e.colour[1]),
                                  static_cast<unsigned char>(255 * e.colour[2])};
    for (vtkIdType c = 0; c < symbol->GetNumberOfCells(); ++c) colours->InsertNextTypedTuple(rgb);
    symbol->GetCellData()->SetScalars(colours);
    Rgb text = textColour;  // VTK takes a non-const pointer
    actor->SetEntry(static_cast<int>(i), symbol, e.label.c_str(), text.data());
  }
}

void LegendLayer::refresh(vtkRenderer* renderer, double topPixels) {
  const int* size = renderer->GetSize();
  if (entries_.empty() || size[0] <= 0 || size[1] <= 0) return;
  std::size_t longest = 0;
  for (const LegendEntry& e : entries_) longest = std::max(longest, e.label.size());
  // Pixel box: ~0.6 em per character plus the symbol column, 1.7 em per row.
  const double w = (0.6 * static_cast<double>(longest) + 3.5) * fontSize_;
  const double h = (1.7 * static_cast<double>(entries_.size()) + 0.6) * fontSize_;
  const double margin = 0.6 * fontSize_;
  const double nw = std::min(0.6, w / size[0]), nh = std::min(0.9, h / size[1]);
  actor_->SetPosition(margin / size[0], 1.0 - nh - (margin + topPixels) / size[1]);
  actor_->SetPosition2(nw, nh);
  actor_->SetPadding(std::max(2, fontSize_ / 4));
}

}  // namespace pfslam::detail
