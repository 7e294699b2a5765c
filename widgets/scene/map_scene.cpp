#include "scene/map_scene.h"

#include <algorithm>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "scene/camera_2d.h"
#include "scene/detail/grid_layer.h"
#include "scene/detail/legend_layer.h"
#include "scene/detail/particle_layer.h"
#include "scene/detail/polyline_layer.h"
#include "scene/detail/robot_layer.h"
#include "scene/detail/scale_bar.h"
#include "scene/detail/scan_layer.h"
#include "scene/detail/texture_layer.h"
#include "scene/engine_labels.h"

namespace pfslam {

void Bounds2::include(double x, double y) {
  if (empty()) {
    xmin = xmax = x;
    ymin = ymax = y;
    return;
  }
  xmin = std::min(xmin, x);
  xmax = std::max(xmax, x);
  ymin = std::min(ymin, y);
  ymax = std::max(ymax, y);
}

void Bounds2::include(const Bounds2& other) {
  if (other.empty()) return;
  include(other.xmin, other.ymin);
  include(other.xmax, other.ymax);
}

namespace {

// Heights (metres) that order the layers under the top-down camera.
constexpr double kTextureZ = 0.01, kGroundTruthZ = 0.02, kDrZ = 0.03, kPfZ = 0.04, kRunZ = 0.045,
                 kParticleZ = 0.05, kScanZ = 0.06, kSecondaryRobotZ = 0.07, kRobotZ = 0.08;

// Trajectory colour of an engine: dead reckoning blue, the primary engine red, a
// comparison engine other than dead reckoning red when the primary is dead reckoning,
// else the comparison colour.
Rgb trajectoryColour(const ScenePalette& c, const std::string& engine, bool primary,
                     bool otherIsDr) {
  if (engine == "dr") return c.drTrajectory;
  if (primary || otherIsDr) return c.pfTrajectory;
  return c.comparisonTrajectory;
}

}  // namespace

struct MapScene::Impl {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> renderSteps;
  SceneOptions options;
  detail::GridLayer grid;
  detail::TextureLayer texture{kTextureZ};
  detail::PolylineLayer groundTruth{kGroundTruthZ};
  detail::PolylineLayer dr{kDrZ};
  detail::PolylineLayer pf{kPfZ};
  detail::ParticleLayer particles{kParticleZ};
  detail::ScanLayer scan{kScanZ};
  detail::RobotLayer secondaryRobot{kSecondaryRobotZ};
  detail::RobotLayer robot{kRobotZ};
  std::vector<std::unique_ptr<detail::PolylineLayer>> runs;  // recorded runs A and B
  std::vector<RunOverlay> runOverlays;
  detail::ScaleBar scaleBar;
  detail::LegendLayer legend;
  vtkNew<vtkTextActor> title;
  vtkNew<vtkCallbackCommand> beforeRender;
  std::shared_ptr<const GroundTruth> groundTruthShown;
  std::string primaryEngine = "pf";
  std::string secondaryEngine = "dr";
  bool primaryIsDr = false;
  bool hasSecondary = false;
  bool fitted = false;
  bool fitPending = false;
  Bounds2 fitBounds;  // empty: dataBounds() at render time

  Impl();
  void applyOptions();
  void updateLegend();
  void prepareRender();
  Bounds2 dataBounds() const;
};

MapScene::Impl::Impl() {
  renderer->SetBackground(options.palette.background.data());
  // VTK 9.1 draws translucent props (texture layer, legend and bar boxes) with
  // order-independent transparency unless depth peeling is on: two float framebuffers
  // and a full-viewport composite pass on every frame. The plain render steps blend
  // them in draw order instead; the layers lie on separate z planes, so depth testing
  // already orders them against the opaque ones.
  renderer->SetPass(renderSteps);
  grid.addTo(renderer);
  texture.addTo(renderer);
  groundTruth.addTo(renderer);
  dr.addTo(renderer);
  pf.addTo(renderer);
  particles.addTo(renderer);
  scan.addTo(renderer);
  secondaryRobot.addTo(renderer);
  robot.addTo(renderer);
  scaleBar.addTo(renderer);
  legend.addTo(renderer);
  renderer->AddViewProp(title);
  title->GetTextProperty()->SetJustificationToCentered();
  title->GetTextProperty()->SetVerticalJustificationToTop();
  title->VisibilityOff();
  fitCamera2d(renderer, Bounds2{}, 1, 1);
  // Camera fitting, scale bar and legend need the viewport size, known only when the
  // renderer is about to draw.
  beforeRender->SetClientData(this);
  beforeRender->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<Impl*>(self)->prepareRender();
  });
  renderer->AddObserver(vtkCommand::StartEvent, beforeRender);
  applyOptions();
}

void MapScene::Impl::applyOptions() {
  const SceneOptions& o = options;
  const ScenePalette& c = o.palette;
  renderer->SetBackground(c.background.data());
  grid.apply(o);
  texture.setStyle(o.textureOpacity, o.showTexture);
  groundTruth.setStyle(c.groundTruth, o.trajectoryWidth, o.showGroundTruth);
  for (std::size_t i = 0; i < runs.size() && i < runOverlays.size(); ++i)
    runs[i]->setStyle(runOverlays[i].colour, o.trajectoryWidth, true);
  const bool secondaryIsDr = secondaryEngine == "dr";
  dr.setStyle(trajectoryColour(c, secondaryEngine, false, primaryIsDr), o.trajectoryWidth,
              o.showDrTrajectory);
  const bool primaryVisible = primaryIsDr ? o.showDrTrajectory : o.showPfTrajectory;
  pf.setStyle(trajectoryColour(c, primaryEngine, true, secondaryIsDr), o.trajectoryWidth,
              primaryVisible);
  particles.apply(o);
  scan.setStyle(c.scan, o.scanPointSize, o.showScan);
  robot.setStyle(primaryIsDr ? c.secondaryRobot : c.robot, o.robotSize, o.showRobot);
  secondaryRobot.setStyle(c.secondaryRobot, o.robotSize, o.showRobot && o.showDrTrajectory);
  scaleBar.apply(o);
  legend.apply(o);
  vtkTextProperty* t = title->GetTextProperty();
  t->SetFontSize(static_cast<int>(1.25 * o.fontSize));
  t->SetColor(c.text.data());
  t->BoldOn();
  t->ShadowOff();
  updateLegend();
}

void MapScene::Impl::updateLegend() {
  const SceneOptions& o = options;
  const ScenePalette& c = o.palette;
  std::vector<detail::LegendEntry> entries;
  using detail::LegendSymbol;
  if (pf.hasData() && (primaryIsDr ? o.showDrTrajectory : o.showPfTrajectory))
    entries.push_back({engineLabel(primaryEngine), LegendSymbol::Line,
                       trajectoryColour(c, primaryEngine, true, secondaryEngine == "dr")});
  if (dr.hasData() && o.showDrTrajectory)
    entries.push_back({engineLabel(secondaryEngine), LegendSymbol::Line,
                       trajectoryColour(c, secondaryEngine, false, primaryIsDr)});
  if (groundTruth.hasData() && o.showGroundTruth)
    entries.push_back({"Ground truth", LegendSymbol::Line, c.groundTruth});
  for (const RunOverlay& run : runOverlays)
    if (!run.poses.empty()) entries.push_back({run.label, LegendSymbol::Line, run.colour});
  if (!scan.bounds().empty() && o.showScan)
    entries.push_back({"Scan end points", LegendSymbol::Dot, c.scan});
  if (!particles.bounds().empty() && o.showParticles)
    entries.push_back({"Particles", LegendSymbol::Dart, {0.13, 0.57, 0.55}});
  if (o.showRobot && !pf.bounds().empty())
    entries.push_back({"Robot", LegendSymbol::Dart, primaryIsDr ? c.secondaryRobot : c.robot});
  legend.setEntries(entries);
}

Bounds2 MapScene::Impl::dataBounds() const {
  // An unobserved grid (not drawn) counts only while nothing else shows where the run is.
  const bool tracks = pf.hasData() || dr.hasData() || groundTruth.hasData();
  Bounds2 b = grid.unobserved() && tracks ? Bounds2{} : grid.bounds();
  b.include(pf.bounds());
  b.include(dr.bounds());
  b.include(groundTruth.bounds());
  for (const auto& run : runs) b.include(run->bounds());
  b.include(particles.bounds());
  b.include(scan.bounds());
  return b;
}

void MapScene::Impl::prepareRender() {
  const int* size = renderer->GetSize();
  const bool hasTitle = title->GetVisibility() != 0;
  const double titleHeight = hasTitle ? 2.0 * options.fontSize : 0.0;
  if (fitPending && size[0] > 0 && size[1] > titleHeight + 1) {
    // Fit into the viewport below the title, then extend the view upwards over it at
    // the same scale.
    const int mapHeight = static_cast<int>(size[1] - titleHeight);
    fitCamera2d(renderer, fitBounds.empty() ? dataBounds() : fitBounds, size[0], mapHeight);
    vtkCamera* camera = renderer->GetActiveCamera();
    const double metresPerPixel = 2.0 * camera->GetParallelScale() / mapHeight;
    camera->SetParallelScale(0.5 * size[1] * metresPerPixel);
    double f[3], p[3];
    camera->GetFocalPoint(f);
    camera->GetPosition(p);
    const double up = 0.5 * titleHeight * metresPerPixel;
    camera->SetFocalPoint(f[0], f[1] + up, f[2]);
    camera->SetPosition(p[0], p[1] + up, p[2]);
    fitPending = false;
  }
  scaleBar.refresh(renderer);
  legend.refresh(renderer, titleHeight);
  title->SetPosition(0.5 * size[0], size[1] - 0.5 * options.fontSize);
}

MapScene::MapScene() : impl_(std::make_unique<Impl>()) {}
MapScene::~MapScene() = default;

void MapScene::update(const SceneInput& input, bool refreshGrid) {
  Impl& d = *impl_;
  const Snapshot* p = input.primary.get();
  const Snapshot* s = input.secondary.get();
  if (refreshGrid || !d.grid.grid()) {
    d.grid.set(p ? p->grid : nullptr);
    d.texture.set(p ? p->texture : nullptr);
  }
  static const std::vector<Pose2> kNoParticles;
  static const std::vector<double> kNoWeights;
  d.particles.set(p ? p->particles : kNoParticles, p ? p->weights : kNoWeights);
  static const std::vector<TimedPose> kNoPoses;
  d.pf.set(p ? p->trajectory : kNoPoses);
  d.dr.set(s ? s->trajectory : input.deadReckoning);
  if (input.groundTruth != d.groundTruthShown) {
    d.groundTruthShown = input.groundTruth;
    d.groundTruth.set(input.groundTruth ? input.groundTruth->poses : kNoPoses);
  }
  static const std::vector<Eigen::Vector2f> kNoScan;
  d.scan.set(p ? p->scanWorld : kNoScan);
  d.robot.set(p && (p->scansProcessed > 0 || !p->trajectory.empty()) ? &p->bestPose : nullptr);
  d.secondaryRobot.set(s && !s->trajectory.empty() ? &s->bestPose : nullptr);
  // Colours and labels follow the engines shown (defaults: pf over dr).
  const std::string primaryEngine = p ? p->engine : std::string("pf");
  const std::string secondaryEngine = s ? s->engine : std::string("dr");
  if (primaryEngine != d.primaryEngine || secondaryEngine != d.secondaryEngine) {
    d.primaryEngine = primaryEngine;
    d.secondaryEngine = secondaryEngine;
    d.primaryIsDr = primaryEngine == "dr";
    d.applyOptions();
  }
  d.updateLegend();
  if (fitOnFirstData && !d.fitted && !d.dataBounds().empty()) {
    d.fitted = true;
    d.fitPending = true;
  }
}

const GridImage* MapScene::shownGrid() const {
  return impl_->grid.grid();
}

void MapScene::setOptions(const SceneOptions& options) {
  impl_->options = options;
  impl_->applyOptions();
}

const SceneOptions& MapScene::options() const {
  return impl_->options;
}

void MapScene::setRunOverlays(const std::vector<RunOverlay>& overlays) {
  Impl& d = *impl_;
  while (d.runs.size() < overlays.size()) {
    d.runs.push_back(std::make_unique<detail::PolylineLayer>(kRunZ));
    d.runs.back()->addTo(d.renderer);
  }
  for (std::size_t i = 0; i < d.runs.size(); ++i) {
    static const std::vector<TimedPose> kNone;
    const bool used = i < overlays.size();
    d.runs[i]->set(used ? overlays[i].poses : kNone);
    d.runs[i]->setStyle(used ? overlays[i].colour : Rgb{0, 0, 0}, d.options.trajectoryWidth, used);
  }
  d.runOverlays = overlays;
  d.updateLegend();
}

const std::vector<LegendEntry>& MapScene::legendEntries() const {
  return impl_->legend.entries();
}

bool MapScene::particleColourRange(double& lo, double& hi) const {
  return impl_->particles.cloudShown(lo, hi);
}

void MapScene::cancelPendingFit() {
  impl_->fitted = true;
  impl_->fitPending = false;
}

void MapScene::setTitle(const std::string& title) {
  impl_->title->SetInput(title.c_str());
  impl_->title->SetVisibility(!title.empty());
}

Bounds2 MapScene::dataBounds() const {
  return impl_->dataBounds();
}

void MapScene::fitCamera() {
  impl_->fitBounds = Bounds2{};
  impl_->fitPending = true;
  impl_->fitted = true;
}

void MapScene::fitCamera(const Bounds2& bounds) {
  impl_->fitBounds = bounds;
  impl_->fitPending = true;
  impl_->fitted = true;
}

vtkRenderer* MapScene::renderer() const {
  return impl_->renderer;
}

}  // namespace pfslam
