#include "scene/detail/particle_layer.h"

#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include "scene/detail/colour_maps.h"
#include "scene/detail/glyph_shapes.h"

namespace pfslam::detail {

ParticleLayer::ParticleLayer(double z) : z_(z), lut_(makeViridisLut()) {
  mapper_->SetInputData(polyData_);
  mapper_->SetSourceData(makeDart());
  mapper_->SetOrientationArray("heading");
  mapper_->SetOrientationModeToDirection();
  mapper_->ScalingOff();
  mapper_->SetLookupTable(lut_);
  mapper_->SetScalarModeToUsePointData();
  mapper_->UseLookupTableScalarRangeOn();
  mapper_->ScalarVisibilityOn();
  actor_->SetMapper(mapper_);
  actor_->GetProperty()->LightingOff();
  actor_->VisibilityOff();

  scalarBar_->SetLookupTable(lut_);
  scalarBar_->SetTitle("weight \xC3\x97 N");
  scalarBar_->SetNumberOfLabels(3);
  scalarBar_->SetLabelFormat("%.2g");
  scalarBar_->SetOrientationToHorizontal();
  scalarBar_->SetTextPositionToPrecedeScalarBar();
  scalarBar_->UnconstrainedFontSizeOn();
  scalarBar_->SetBarRatio(0.3);
  scalarBar_->DrawBackgroundOn();
  scalarBar_->GetBackgroundProperty()->SetColor(1.0, 1.0, 1.0);
  scalarBar_->GetBackgroundProperty()->SetOpacity(0.85);
  scalarBar_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  scalarBar_->SetPosition(0.70, 0.02);
  scalarBar_->SetPosition2(0.28, 0.11);
  scalarBar_->VisibilityOff();
}

ParticleLayer::~ParticleLayer() = default;

void ParticleLayer::addTo(vtkRenderer* renderer) {
  renderer->AddActor(actor_);
  renderer->AddViewProp(scalarBar_);
}

void ParticleLayer::set(const std::vector<Pose2>& particles, const std::vector<double>& weights) {
  const std::size_t n = particles.size();
  const bool weighted = weights.size() == n;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  vtkNew<vtkDoubleArray> heading;
  heading->SetName("heading");
  heading->SetNumberOfComponents(3);
  heading->SetNumberOfTuples(static_cast<vtkIdType>(n));
  // Relative weight w·N: 1 is the mean weight, whatever the particle count.
  vtkNew<vtkDoubleArray> relative;
  relative->SetName("relativeWeight");
  relative->SetNumberOfTuples(static_cast<vtkIdType>(n));
  bounds_ = Bounds2{};
  double lo = 1.0, hi = 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Pose2& p = particles[i];
    const auto id = static_cast<vtkIdType>(i);
    points->SetPoint(id, p.x, p.y, z_);
    heading->SetTuple3(id, std::cos(p.theta), std::sin(p.theta), 0.0);
    const double w = weighted ? weights[i] * static_cast<double>(n) : 1.0;
    relative->SetValue(id, w);
    lo = i == 0 ? w : std::min(lo, w);
    hi = i == 0 ? w : std::max(hi, w);
    bounds_.include(p.x, p.y);
  }
  if (n < 2) bounds_ = Bounds2{};  // no cloud (see updateVisibility)
  if (hi - lo < 1e-6) lo = std::max(0.0, hi - 0.5), hi = lo + 1.0;  // flat weights: mid colour
  lut_->SetRange(lo, hi);
  polyData_->SetPoints(points);
  polyData_->GetPointData()->AddArray(heading);
  polyData_->GetPointData()->SetScalars(relative);
  polyData_->Modified();
  updateVisibility();
}

void ParticleLayer::apply(const SceneOptions& options) {
  visible_ = options.showParticles;
  barVisible_ = options.showWeightBar;
  mapper_->SetScaleFactor(options.particleSize);
  for (vtkTextProperty* text :
       {scalarBar_->GetTitleTextProperty(), scalarBar_->GetLabelTextProperty()}) {
    text->SetColor(options.palette.text[0], options.palette.text[1], options.palette.text[2]);
    text->SetFontSize(options.fontSize);
    text->BoldOff();
    text->ItalicOff();
    text->ShadowOff();
  }
  updateVisibility();
}

bool ParticleLayer::cloudShown(double& lo, double& hi) const {
  const double* range = lut_->GetRange();
  lo = range[0];
  hi = range[1];
  return visible_ && polyData_->GetNumberOfPoints() > 1;
}

void ParticleLayer::updateVisibility() {
  // One "particle" is an engine's single pose (dead reckoning): the robot marker shows
  // it; a cloud and a weight bar need at least two.
  const bool has = polyData_->GetNumberOfPoints() > 1;
  actor_->SetVisibility(visible_ && has);
  scalarBar_->SetVisibility(visible_ && barVisible_ && has);
}

}  // namespace pfslam::detail
