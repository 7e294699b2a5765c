#pragma once
// MapScene: the 2D map view as VTK actors (grid, texture, particles, trajectories,
// scan, robot, legend, scale bar) in one vtkRenderer with a parallel-projection
// camera looking down the world z axis (x right, y up, metres).
//
// Updating is cheap: actors are built once, update() only swaps the grid's log-odds
// array (zero copy: the GridImage is kept alive by the scene) and refills small point
// arrays. Not thread-safe: call from the thread that renders (the GUI thread).
//
// A MapScene's renderer belongs to one render window at a time (the GUI view or an
// offscreen export); to export while it is shown, build a second MapScene from the
// same SceneInput (that costs one update()).
#include <array>
#include <memory>

#include "scene/legend_entry.h"
#include "scene/run_overlay.h"
#include "scene/scene_input.h"
#include "scene/scene_options.h"

class vtkRenderer;

namespace pfslam {

// World-space axis-aligned box, metres. Empty when xmin > xmax.
struct Bounds2 {
  double xmin = 1.0, xmax = -1.0, ymin = 1.0, ymax = -1.0;
  bool empty() const { return xmin > xmax || ymin > ymax; }
  void include(double x, double y);
  void include(const Bounds2& other);
};

class MapScene {
 public:
  MapScene();
  ~MapScene();
  MapScene(const MapScene&) = delete;
  MapScene& operator=(const MapScene&) = delete;

  // Replaces what is shown. Cheap; keeps the camera unless fitOnFirstData and this is
  // the first input with data (then the camera is fitted once). With refreshGrid false
  // the grid and texture shown stay (when there are any): a live view uploads a new
  // grid image only a few times a second while particles and scan follow every frame.
  void update(const SceneInput& input, bool refreshGrid = true);
  // The grid shown (null when none).
  const GridImage* shownGrid() const;
  void setOptions(const SceneOptions& options);
  const SceneOptions& options() const;

  // Recorded runs' trajectories drawn over the map, listed in the legend (empty = none).
  void setRunOverlays(const std::vector<RunOverlay>& overlays);

  // What the legend lists (whether or not the in-view legend box is shown).
  const std::vector<LegendEntry>& legendEntries() const;
  // True when a particle cloud is drawn; its colour range (weight × N) in lo, hi.
  bool particleColourRange(double& lo, double& hi) const;
  // The camera is set by the caller from now on: no fit on the first data or pending.
  void cancelPendingFit();

  // Optional caption drawn at the top centre (e.g. "Particle filter"); empty = none.
  void setTitle(const std::string& title);

  // World bounds of everything with data (grid, trajectories, particles, scan).
  Bounds2 dataBounds() const;
  // Fits the camera to dataBounds() (or to `bounds` when given) with a margin, keeping
  // the aspect ratio of the renderer's viewport.
  void fitCamera();
  void fitCamera(const Bounds2& bounds);

  // The renderer holding every actor; add it to a render window (its viewport may be
  // set to show several scenes side by side).
  vtkRenderer* renderer() const;

  bool fitOnFirstData = true;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pfslam
