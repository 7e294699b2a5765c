#pragma once
// MapView: the map views of the workbench over scene's MapScene and the VTK bridge.
//  - Overlay: one map (the particle filter's grid, particles, scan, robot) with the PF,
//    dead-reckoning and ground-truth trajectories drawn over it;
//  - SideBySide: dead reckoning (left) and the particle filter (right), each on its own
//    map, in two viewports of one render window sharing one vtkCamera (linked pan/zoom).
// Frames arrive from the SessionController's repaint timer; setFrame() only updates the
// scenes' arrays and schedules a repaint. Rendered frames are counted (the fps figure).
#include <memory>

#include <QWidget>

#include "scene/map_scene.h"
#include "scene/scene_input.h"
#include "scene/scene_options.h"
#include "workbench/run_frame.h"

class vtkCamera;

namespace pfslam {

class VtkViewWidget;

enum class MapLayout { Overlay, SideBySide };

class MapView : public QWidget {
  Q_OBJECT
 public:
  explicit MapView(QWidget* parent = nullptr);
  ~MapView() override;

  void setFrame(const RunFramePtr& frame);
  void setGroundTruth(std::shared_ptr<const GroundTruth> truth);
  void setSceneOptions(const SceneOptions& options);
  // Occupied/free probability thresholds of the thresholded view (display only).
  void setThresholds(double occupied, double free);
  void setLayout(MapLayout layout);
  MapLayout layout() const { return layout_; }
  // Clears what is shown (a new dataset) and fits the camera on the next data.
  void clear();

  // What the views show now (for exports, which render their own scenes from it).
  SceneInput overlayInput() const;
  SceneInput pfInput() const;
  SceneInput drInput() const;
  const SceneOptions& sceneOptions() const { return options_; }
  RunFramePtr frame() const { return frame_; }

  VtkViewWidget* viewWidget() const;
  // The camera both maps share.
  vtkCamera* camera() const;
  MapScene& pfScene() { return *pfScene_; }
  MapScene& drScene() { return *drScene_; }
  // Frames the view has rendered (paintGL calls) since it was created.
  long long paintCount() const;

 public slots:
  void fitView();

 private:
  void applyInputs();
  SnapshotPtr withThresholds(const SnapshotPtr& snapshot) const;

  class CountingView;
  CountingView* view_;
  std::unique_ptr<MapScene> pfScene_;
  std::unique_ptr<MapScene> drScene_;
  MapLayout layout_ = MapLayout::Overlay;
  SceneOptions options_;
  RunFramePtr frame_;
  std::shared_ptr<const GroundTruth> truth_;
  double occupied_ = -1.0;  // < 0: use the grid's own thresholds
  double free_ = -1.0;
  // Grids re-thresholded for display, cached by the source grid.
  mutable std::shared_ptr<const GridImage> cachedSource_[2];
  mutable std::shared_ptr<const GridImage> cachedCopy_[2];
};

}  // namespace pfslam
