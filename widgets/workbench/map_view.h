#pragma once
// MapView: the map views of the workbench over scene's MapScene and the VTK bridge.
//  - Overlay: one map (the primary engine's grid, particles, scan, robot — the particle
//    filter by default) with the primary, comparison (dead reckoning by default) and
//    ground-truth trajectories drawn over it;
//  - SideBySide: the comparison engine (left) and the primary engine (right), each on
//    its own map, in two viewports of one render window sharing one vtkCamera (linked
//    pan/zoom), titled by engine.
// Frames arrive from the SessionController's repaint timer; setFrame() only updates the
// scenes' arrays (a grid is re-uploaded only when its pointer changes) and schedules a
// repaint. Rendered frames and the time spent are counted (the fps figure).
#include <memory>

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "scene/map_scene.h"
#include "scene/scene_input.h"
#include "scene/scene_options.h"
#include "workbench/run_frame.h"

class vtkCamera;

namespace pfslam {

class MapTools;
class VtkViewWidget;

enum class MapLayout { Overlay, SideBySide };

class MapView : public QWidget {
  Q_OBJECT
 public:
  // A new grid image (a texture upload) at most this often while frames stream in;
  // the newest grid is always shown once the frames pause.
  static constexpr int kGridRefreshMs = 200;
  // A fit shows at least this many metres in x and y.
  static constexpr double kMinFitMetres = 8.0;

  explicit MapView(QWidget* parent = nullptr);
  ~MapView() override;

  // `streaming`: frames keep coming (a run in progress): the grid may lag by up to
  // kGridRefreshMs. Otherwise (a step, a pause, the timeline) everything is current.
  void setFrame(const RunFramePtr& frame, bool streaming = false);
  void setGroundTruth(std::shared_ptr<const GroundTruth> truth);
  void setSceneOptions(const SceneOptions& options);
  // Occupied/free probability thresholds of the thresholded view (display only).
  void setThresholds(double occupied, double free);
  void setLayout(MapLayout layout);
  MapLayout layout() const { return layout_; }
  // Clears what is shown (a new dataset) and fits the camera on the next data.
  void clear();
  // Follow-robot camera: the view re-centres on the primary robot when it nears the
  // edge of the view (pan and zoom by hand still work in between).
  void setFollow(bool follow);
  // Recorded runs' trajectories over the primary map (the Runs panel's A and B); empty =
  // none. Kept across frames and datasets until replaced.
  void setRunOverlays(const std::vector<RunOverlay>& overlays);
  const std::vector<RunOverlay>& runOverlays() const { return runOverlays_; }
  bool follows() const { return follow_; }

  // What the views show now (for exports, which render their own scenes from it).
  SceneInput overlayInput() const;
  SceneInput primaryInput() const;
  SceneInput comparedInput() const;
  const SceneOptions& sceneOptions() const { return options_; }
  RunFramePtr frame() const { return frame_; }
  // True while the newest frame's grid waits for its deferred upload (kGridRefreshMs):
  // until then the view shows the previous grid under the newest trajectories.
  bool gridPending() const { return gridTimer_.isActive(); }

  VtkViewWidget* viewWidget() const;
  // Cursor readout and measure tool over the view.
  MapTools* tools() const { return tools_; }
  // The camera both maps share.
  vtkCamera* camera() const;
  MapScene& primaryScene() { return *primaryScene_; }
  MapScene& comparedScene() { return *comparedScene_; }
  // Frames the view has rendered (renderFrame calls) since it was created, and the
  // milliseconds spent rendering them and updating the scenes (setFrame).
  long long paintCount() const;
  double paintMs() const;
  double updateMs() const { return updateMs_; }

 public slots:
  void fitView();

 private:
  // refreshGrid false: keep the grids shown (see kGridRefreshMs).
  void applyInputs(bool refreshGrid = true);
  void applyTitles();
  // What a fit shows: the primary map's data, and the comparison map's side by side.
  Bounds2 fitBounds() const;
  void keepRobotInView();

  class CountingView;
  CountingView* view_;
  MapTools* tools_;
  std::unique_ptr<MapScene> primaryScene_;
  std::unique_ptr<MapScene> comparedScene_;
  MapLayout layout_ = MapLayout::Overlay;
  SceneOptions options_;
  RunFramePtr frame_;
  std::shared_ptr<const GroundTruth> truth_;
  std::string titles_[2];  // shown side by side: comparison (left), primary (right)
  double updateMs_ = 0.0;
  QElapsedTimer sinceGrid_;  // since a grid was last handed to the scenes
  QTimer gridTimer_;         // shows the newest grid when frames stop coming
  bool fitOnData_ = true;    // fit both maps when the first data arrives
  bool follow_ = false;
  std::vector<RunOverlay> runOverlays_;
};

}  // namespace pfslam
