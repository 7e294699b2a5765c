#pragma once
// Display options of the map view. Every option is applied by MapScene::setOptions()
// without touching the data: the grid keeps its log-odds and only swaps lookup
// tables, layers only toggle visibility or colours.
#include <array>

namespace pfslam {

// How occupancy cells are drawn.
enum class GridStyle {
  Probability,  // grey level = 1 - p(occupied): free white, occupied black, unknown mid grey
  Thresholded,  // three classes by GridImage::freeThreshold / occupiedThreshold
};

// Linear RGB in [0, 1].
using Rgb = std::array<double, 3>;

struct ScenePalette {
  Rgb background{1.0, 1.0, 1.0};
  Rgb pfTrajectory{0.84, 0.15, 0.16};          // red
  Rgb drTrajectory{0.12, 0.47, 0.71};          // blue
  Rgb comparisonTrajectory{0.55, 0.34, 0.29};  // brown: a second filter compared
  Rgb groundTruth{0.17, 0.63, 0.17};           // green
  Rgb scan{1.0, 0.5, 0.05};                    // orange
  Rgb robot{0.58, 0.40, 0.74};                 // purple
  Rgb secondaryRobot{0.12, 0.47, 0.71};        // same hue as the DR trajectory
  Rgb text{0.1, 0.1, 0.1};
};

struct SceneOptions {
  GridStyle gridStyle = GridStyle::Probability;
  bool showGrid = true;
  bool showTexture = true;
  double textureOpacity = 0.7;  // 0 = invisible, 1 = opaque (observed cells only)
  bool showParticles = true;
  bool showWeightBar = true;     // scalar bar of the particle weight colour map
  bool showPfTrajectory = true;  // the primary engine's trajectory (PF by default)
  bool showDrTrajectory = true;  // the comparison engine's (DR by default)
  bool showGroundTruth = true;
  bool showScan = true;
  bool showRobot = true;
  bool showLegend = true;
  bool showScaleBar = true;
  double particleSize = 0.15;    // glyph length, metres
  double robotSize = 0.6;        // robot triangle length, metres
  double trajectoryWidth = 2.5;  // line width, pixels
  double scanPointSize = 3.0;    // pixels
  int fontSize = 16;             // legend/scale bar text, pixels
  // Occupied/free probability thresholds of the thresholded view; < 0: the grid's own
  // (GridImage::occupiedThreshold / freeThreshold). Display only, no copy of the grid.
  double occupiedThreshold = -1.0;
  double freeThreshold = -1.0;
  ScenePalette palette;
};

}  // namespace pfslam
