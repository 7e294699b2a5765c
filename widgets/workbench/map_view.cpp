#include "workbench/map_view.h"

#include <QElapsedTimer>
#include <QVBoxLayout>

#include <cmath>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "bridge/vtk_view_widget.h"
#include "scene/engine_labels.h"
#include "workbench/map_tools.h"

namespace pfslam {

// The bridge widget, counting the frames it renders.
class MapView::CountingView : public VtkViewWidget {
 public:
  using VtkViewWidget::VtkViewWidget;
  long long frames() const { return frames_; }
  double milliseconds() const { return ms_; }

 protected:
  void renderFrame() override {
    QElapsedTimer clock;
    clock.start();
    ++frames_;
    VtkViewWidget::renderFrame();
    ms_ += clock.nsecsElapsed() / 1e6;
  }

 private:
  long long frames_ = 0;
  double ms_ = 0.0;
};

MapView::MapView(QWidget* parent)
    : QWidget(parent),
      view_(new CountingView(this)),
      tools_(new MapTools(view_)),
      primaryScene_(std::make_unique<MapScene>()),
      comparedScene_(std::make_unique<MapScene>()) {
  auto* box = new QVBoxLayout(this);
  box->setContentsMargins(0, 0, 0, 0);
  box->addWidget(view_);
  view_->setMinimumSize(320, 240);
  view_->setToolTip(tr("Drag to pan, wheel to zoom, double-click (or F) to fit; M: measure"));
  // One camera for both maps: panning or zooming one pans and zooms the other.
  comparedScene_->renderer()->SetActiveCamera(primaryScene_->renderer()->GetActiveCamera());
  // Both maps fit to the same bounds: they share one camera and have viewports of the
  // same size, so each renderer's fit (done as it is about to draw) gives the same view
  // and the same scale bar; fitting only one left the map drawn first a frame behind.
  view_->setFitFunction([this](vtkRenderer*) {
    const Bounds2 bounds = fitBounds();
    primaryScene_->fitCamera(bounds);
    if (layout_ == MapLayout::SideBySide) comparedScene_->fitCamera(bounds);
  });
  primaryScene_->fitOnFirstData = false;  // MapView fits both maps itself (applyInputs)
  comparedScene_->fitOnFirstData = false;
  gridTimer_.setSingleShot(true);
  connect(&gridTimer_, &QTimer::timeout, this, [this] { applyInputs(true); });
  setLayout(MapLayout::Overlay);
}

MapView::~MapView() {
  // The bridge must let go of the renderers before the scenes are destroyed.
  view_->removeRenderer(primaryScene_->renderer());
  view_->removeRenderer(comparedScene_->renderer());
}

void MapView::setLayout(MapLayout layout) {
  layout_ = layout;
  view_->removeRenderer(primaryScene_->renderer());
  view_->removeRenderer(comparedScene_->renderer());
  if (layout == MapLayout::SideBySide) {
    comparedScene_->renderer()->SetViewport(0.0, 0.0, 0.5, 1.0);
    primaryScene_->renderer()->SetViewport(0.5, 0.0, 1.0, 1.0);
    view_->addRenderer(comparedScene_->renderer());
  } else {
    primaryScene_->renderer()->SetViewport(0.0, 0.0, 1.0, 1.0);
  }
  titles_[0].clear();
  titles_[1].clear();
  view_->addRenderer(primaryScene_->renderer());
  applyInputs();
  fitView();
}

void MapView::applyTitles() {
  // Side by side: each map is titled by its engine (the comparison engine on the left).
  std::string left, right;
  if (layout_ == MapLayout::SideBySide) {
    left = frame_ && frame_->compared ? engineLabel(frame_->compared->engine) : std::string("—");
    right = frame_ && frame_->primary ? engineLabel(frame_->primary->engine) : std::string("—");
    if (!frame_) left = "Comparison", right = "Main engine";
  }
  if (left != titles_[0]) comparedScene_->setTitle(titles_[0] = left);
  if (right != titles_[1]) primaryScene_->setTitle(titles_[1] = right);
}

void MapView::setFrame(const RunFramePtr& frame, bool streaming) {
  QElapsedTimer clock;
  clock.start();
  frame_ = frame;
  // The grid image changes with every scan; uploading it is the costly part of a
  // frame, so while frames stream in a new grid goes to the scenes at most every
  // kGridRefreshMs (particles, scan and trajectories follow every frame).
  const bool due = !streaming || !sinceGrid_.isValid() || sinceGrid_.elapsed() >= kGridRefreshMs;
  applyInputs(due);
  if (!due && !gridTimer_.isActive())
    gridTimer_.start(static_cast<int>(kGridRefreshMs - sinceGrid_.elapsed()));
  updateMs_ += clock.nsecsElapsed() / 1e6;
}

void MapView::setGroundTruth(std::shared_ptr<const GroundTruth> truth) {
  truth_ = std::move(truth);
  applyInputs();
}

void MapView::setSceneOptions(const SceneOptions& options) {
  const double occupied = options_.occupiedThreshold, free = options_.freeThreshold;
  options_ = options;
  options_.occupiedThreshold = occupied;  // set by setThresholds() (Parameters panel)
  options_.freeThreshold = free;
  primaryScene_->setOptions(options_);
  comparedScene_->setOptions(options_);
  view_->update();
}

void MapView::setThresholds(double occupied, double free) {
  // A lookup-table change only: the grids are not copied.
  if (options_.occupiedThreshold == occupied && options_.freeThreshold == free) return;
  options_.occupiedThreshold = occupied;
  options_.freeThreshold = free;
  primaryScene_->setOptions(options_);
  comparedScene_->setOptions(options_);
  view_->update();
}

void MapView::clear() {
  frame_.reset();
  truth_.reset();
  view_->removeRenderer(primaryScene_->renderer());
  view_->removeRenderer(comparedScene_->renderer());
  primaryScene_ = std::make_unique<MapScene>();
  comparedScene_ = std::make_unique<MapScene>();
  comparedScene_->renderer()->SetActiveCamera(primaryScene_->renderer()->GetActiveCamera());
  primaryScene_->fitOnFirstData = false;
  comparedScene_->fitOnFirstData = false;
  fitOnData_ = true;
  primaryScene_->setOptions(options_);
  comparedScene_->setOptions(options_);
  setLayout(layout_);
}

SceneInput MapView::overlayInput() const {
  SceneInput input;
  if (frame_) {
    input.primary = frame_->primary;
    input.secondary = frame_->compared;
  }
  input.groundTruth = truth_;
  return input;
}

SceneInput MapView::primaryInput() const {
  SceneInput input;
  if (frame_) input.primary = frame_->primary;
  input.groundTruth = truth_;
  return input;
}

SceneInput MapView::comparedInput() const {
  SceneInput input;
  if (frame_) input.primary = frame_->compared;
  input.groundTruth = truth_;
  return input;
}

void MapView::applyInputs(bool refreshGrid) {
  applyTitles();
  if (refreshGrid) {
    gridTimer_.stop();
    sinceGrid_.start();
  }
  if (layout_ == MapLayout::SideBySide) {
    primaryScene_->update(primaryInput(), refreshGrid);
    comparedScene_->update(comparedInput(), refreshGrid);
  } else {
    primaryScene_->update(overlayInput(), refreshGrid);
  }
  if (fitOnData_ && !fitBounds().empty()) {
    // A new dataset: fitted on every frame until the first scan (or, without LiDAR,
    // the first motion) has been drawn, then left to the user.
    const SnapshotPtr& shown = frame_ ? frame_->primary : nullptr;
    fitOnData_ = !(shown && (shown->scansProcessed > 0 || shown->trajectory.size() > 1));
    fitView();
  } else if (follow_) {
    keepRobotInView();
  }
  view_->update();
}

Bounds2 MapView::fitBounds() const {
  Bounds2 bounds = primaryScene_->dataBounds();
  if (layout_ == MapLayout::SideBySide) bounds.include(comparedScene_->dataBounds());
  // Before the first scan the data may be a particle cloud at the start pose (or one
  // map tile): show at least kMinFitMetres around it, not a dart filling the view.
  if (!bounds.empty()) {
    const double cx = 0.5 * (bounds.xmin + bounds.xmax), cy = 0.5 * (bounds.ymin + bounds.ymax);
    const double half = 0.5 * kMinFitMetres;
    bounds.include(cx - half, cy - half);
    bounds.include(cx + half, cy + half);
  }
  return bounds;
}

void MapView::setRunOverlays(const std::vector<RunOverlay>& overlays) {
  runOverlays_ = overlays;
  primaryScene_->setRunOverlays(overlays);
  view_->update();
}

void MapView::setFollow(bool follow) {
  follow_ = follow;
  if (follow_) keepRobotInView();
  view_->update();
}

void MapView::keepRobotInView() {
  // Follow-robot camera: when the primary robot leaves the middle 60 % of the view, the
  // shared camera is re-centred on it (the zoom stays). Metres, world frame.
  if (!frame_ || !frame_->primary) return;
  const Pose2& robot = frame_->primary->bestPose;
  vtkCamera* camera = this->camera();
  const int* size = primaryScene_->renderer()->GetSize();
  if (size[1] <= 0) return;
  const double halfH = camera->GetParallelScale();
  const double halfW = halfH * size[0] / size[1];
  double f[3], p[3];
  camera->GetFocalPoint(f);
  camera->GetPosition(p);
  if (std::abs(robot.x - f[0]) <= 0.6 * halfW && std::abs(robot.y - f[1]) <= 0.6 * halfH) return;
  camera->SetFocalPoint(robot.x, robot.y, f[2]);
  camera->SetPosition(robot.x, robot.y, p[2]);
  emit view_->cameraChanged();
}

void MapView::fitView() {
  view_->fitView();
}

vtkCamera* MapView::camera() const {
  return primaryScene_->renderer()->GetActiveCamera();
}

long long MapView::paintCount() const {
  return view_->frames();
}

double MapView::paintMs() const {
  return view_->milliseconds();
}

VtkViewWidget* MapView::viewWidget() const {
  return view_;
}

}  // namespace pfslam
