#include "scene/detail/scale_bar.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace pfslam::detail {
namespace {

void setRectangle(vtkPolyData* poly, double x0, double y0, double x1, double y1) {
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(x0, y0, 0.0);
  points->InsertNextPoint(x1, y0, 0.0);
  points->InsertNextPoint(x1, y1, 0.0);
  points->InsertNextPoint(x0, y1, 0.0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType quad[4] = {0, 1, 2, 3};
  polys->InsertNextCell(4, quad);
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->Modified();
}

}  // namespace

double niceScaleLength(double targetMetres) {
  if (!(targetMetres > 1e-3)) return 1e-3;
  const double decade = std::pow(10.0, std::floor(std::log10(targetMetres)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= targetMetres) return m * decade;
  return decade;
}

std::string scaleLabel(double metres) {
  char text[32];
  if (metres >= 1000.0)
    std::snprintf(text, sizeof text, "%g km", metres / 1000.0);
  else if (metres >= 1.0)
    std::snprintf(text, sizeof text, "%g m", metres);
  else if (metres >= 0.01)
    std::snprintf(text, sizeof text, "%g cm", metres * 100.0);
  else
    std::snprintf(text, sizeof text, "%g mm", metres * 1000.0);
  return text;
}

ScaleBar::ScaleBar() {
  for (auto [poly, actor] :
       {std::pair{bar_.Get(), barActor_.Get()}, {box_.Get(), boxActor_.Get()}}) {
    vtkNew<vtkPolyDataMapper2D> mapper;
    mapper->SetInputData(poly);
    vtkNew<vtkCoordinate> viewportPixels;  // points are pixels of this renderer's viewport
    viewportPixels->SetCoordinateSystemToViewport();
    mapper->SetTransformCoordinate(viewportPixels);
    actor->SetMapper(mapper);
  }
  barActor_->GetProperty()->SetColor(0.0, 0.0, 0.0);
  boxActor_->GetProperty()->SetColor(1.0, 1.0, 1.0);
  boxActor_->GetProperty()->SetOpacity(0.85);
  label_->GetTextProperty()->SetJustificationToCentered();
  label_->GetTextProperty()->SetVerticalJustificationToBottom();
}

ScaleBar::~ScaleBar() = default;

void ScaleBar::addTo(vtkRenderer* renderer) {
  renderer->AddViewProp(boxActor_);
  renderer->AddViewProp(barActor_);
  renderer->AddViewProp(label_);
}

void ScaleBar::apply(const SceneOptions& options) {
  visible_ = options.showScaleBar;
  fontSize_ = options.fontSize;
  vtkTextProperty* text = label_->GetTextProperty();
  text->SetFontSize(fontSize_);
  text->SetColor(options.palette.text[0], options.palette.text[1], options.palette.text[2]);
  text->BoldOff();
  text->ShadowOff();
}

void ScaleBar::refresh(vtkRenderer* renderer) {
  const int* size = renderer->GetSize();
  vtkCamera* camera = renderer->GetActiveCamera();
  const bool show = visible_ && size[0] > 0 && size[1] > 0 && camera->GetParallelProjection();
  for (vtkProp* prop :
       {static_cast<vtkProp*>(barActor_.Get()), static_cast<vtkProp*>(boxActor_.Get()),
        static_cast<vtkProp*>(label_.Get())})
    prop->SetVisibility(show);
  if (!show) return;
  // Parallel scale = half the viewport height in world units.
  const double metresPerPixel = 2.0 * camera->GetParallelScale() / size[1];
  lengthMetres_ = niceScaleLength(0.2 * size[0] * metresPerPixel);
  const double px = lengthMetres_ / metresPerPixel;
  const double margin = 0.6 * fontSize_, x0 = 1.5 * margin, y0 = 1.2 * margin;
  const double thick = std::max(3.0, 0.3 * fontSize_);
  // The bar: a filled rectangle with end ticks, in viewport pixels.
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  auto rect = [&](double ax, double ay, double bx, double by) {
    const vtkIdType ids[4] = {
        points->InsertNextPoint(ax, ay, 0), points->InsertNextPoint(bx, ay, 0),
        points->InsertNextPoint(bx, by, 0), points->InsertNextPoint(ax, by, 0)};
    polys->InsertNextCell(4, ids);
  };
  rect(x0, y0, x0 + px, y0 + thick);
  rect(x0, y0, x0 + 2, y0 + 2.5 * thick);
  rect(x0 + px - 2, y0, x0 + px, y0 + 2.5 * thick);
  bar_->SetPoints(points);
  bar_->SetPolys(polys);
  bar_->Modified();
  setRectangle(box_, x0 - margin, y0 - 0.8 * margin, x0 + px + margin,
               y0 + 2.5 * thick + 1.6 * fontSize_ + 0.5 * margin);
  label_->SetInput(scaleLabel(lengthMetres_).c_str());
  label_->SetPosition(x0 + 0.5 * px, y0 + 2.5 * thick + 0.2 * fontSize_);
}

}  // namespace pfslam::detail
