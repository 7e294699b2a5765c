#include "workbench/map_view.h"

#include <QVBoxLayout>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "bridge/vtk_view_widget.h"

namespace pfslam {

// The bridge widget, counting the frames it renders.
class MapView::CountingView : public VtkViewWidget {
 public:
  using VtkViewWidget::VtkViewWidget;
  long long frames() const { return frames_; }

 protected:
  void paintGL() override {
    ++frames_;
    VtkViewWidget::paintGL();
  }

 private:
  long long frames_ = 0;
};

MapView::MapView(QWidget* parent)
    : QWidget(parent),
      view_(new CountingView(this)),
      pfScene_(std::make_unique<MapScene>()),
      drScene_(std::make_unique<MapScene>()) {
  auto* box = new QVBoxLayout(this);
  box->setContentsMargins(0, 0, 0, 0);
  box->addWidget(view_);
  view_->setMinimumSize(320, 240);
  view_->setToolTip(tr("Drag to pan, wheel to zoom, double-click (or F) to fit"));
  // One camera for both maps: panning or zooming one pans and zooms the other.
  drScene_->renderer()->SetActiveCamera(pfScene_->renderer()->GetActiveCamera());
  view_->setFitFunction([this](vtkRenderer*) {
    Bounds2 bounds = pfScene_->dataBounds();
    if (layout_ == MapLayout::SideBySide) bounds.include(drScene_->dataBounds());
    pfScene_->fitCamera(bounds);
  });
  setLayout(MapLayout::Overlay);
}

MapView::~MapView() {
  // The bridge must let go of the renderers before the scenes are destroyed.
  view_->removeRenderer(pfScene_->renderer());
  view_->removeRenderer(drScene_->renderer());
}

void MapView::setLayout(MapLayout layout) {
  layout_ = layout;
  view_->removeRenderer(pfScene_->renderer());
  view_->removeRenderer(drScene_->renderer());
  if (layout == MapLayout::SideBySide) {
    drScene_->renderer()->SetViewport(0.0, 0.0, 0.5, 1.0);
    pfScene_->renderer()->SetViewport(0.5, 0.0, 1.0, 1.0);
    drScene_->setTitle("Dead reckoning");
    pfScene_->setTitle("Particle filter");
    view_->addRenderer(drScene_->renderer());
  } else {
    pfScene_->renderer()->SetViewport(0.0, 0.0, 1.0, 1.0);
    pfScene_->setTitle("");
  }
  view_->addRenderer(pfScene_->renderer());
  applyInputs();
  fitView();
}

void MapView::setFrame(const RunFramePtr& frame) {
  frame_ = frame;
  applyInputs();
}

void MapView::setGroundTruth(std::shared_ptr<const GroundTruth> truth) {
  truth_ = std::move(truth);
  applyInputs();
}

void MapView::setSceneOptions(const SceneOptions& options) {
  options_ = options;
  pfScene_->setOptions(options);
  drScene_->setOptions(options);
  view_->update();
}

void MapView::setThresholds(double occupied, double free) {
  occupied_ = occupied;
  free_ = free;
  cachedSource_[0] = cachedSource_[1] = nullptr;
  applyInputs();
}

void MapView::clear() {
  frame_.reset();
  truth_.reset();
  view_->removeRenderer(pfScene_->renderer());
  view_->removeRenderer(drScene_->renderer());
  pfScene_ = std::make_unique<MapScene>();
  drScene_ = std::make_unique<MapScene>();
  drScene_->renderer()->SetActiveCamera(pfScene_->renderer()->GetActiveCamera());
  pfScene_->setOptions(options_);
  drScene_->setOptions(options_);
  setLayout(layout_);
}

SnapshotPtr MapView::withThresholds(const SnapshotPtr& snapshot) const {
  if (!snapshot || !snapshot->grid || occupied_ < 0.0) return snapshot;
  const GridImage& grid = *snapshot->grid;
  if (grid.occupiedThreshold == occupied_ && grid.freeThreshold == free_) return snapshot;
  const int slot = snapshot->engine == "dr" ? 1 : 0;
  if (cachedSource_[slot] != snapshot->grid) {
    auto copy = std::make_shared<GridImage>(grid);
    copy->occupiedThreshold = occupied_;
    copy->freeThreshold = free_;
    cachedSource_[slot] = snapshot->grid;
    cachedCopy_[slot] = std::move(copy);
  }
  auto shown = std::make_shared<Snapshot>(*snapshot);
  shown->grid = cachedCopy_[slot];
  return shown;
}

SceneInput MapView::overlayInput() const {
  SceneInput input;
  if (frame_) {
    input.primary = withThresholds(frame_->pf);
    input.secondary = frame_->dr;
  }
  input.groundTruth = truth_;
  return input;
}

SceneInput MapView::pfInput() const {
  SceneInput input;
  if (frame_) input.primary = withThresholds(frame_->pf);
  input.groundTruth = truth_;
  return input;
}

SceneInput MapView::drInput() const {
  SceneInput input;
  if (frame_) input.primary = withThresholds(frame_->dr);
  input.groundTruth = truth_;
  return input;
}

void MapView::applyInputs() {
  if (layout_ == MapLayout::SideBySide) {
    pfScene_->update(pfInput());
    drScene_->update(drInput());
  } else {
    pfScene_->update(overlayInput());
  }
  view_->update();
}

void MapView::fitView() {
  view_->fitView();
}

vtkCamera* MapView::camera() const {
  return pfScene_->renderer()->GetActiveCamera();
}

long long MapView::paintCount() const {
  return view_->frames();
}

VtkViewWidget* MapView::viewWidget() const {
  return view_;
}

}  // namespace pfslam
