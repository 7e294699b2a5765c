#pragma once
// ScoreRaster and MaxPyramid: the precomputed grids of the branch-and-bound correlative
// scan matcher (Olson, "Real-time correlative scan matching", ICRA 2009; Hess, Kohler,
// Rapp, Andor, "Real-time loop closure in 2D LIDAR SLAM", ICRA 2016, §V.B).
//
// ScoreRaster: a dense rectangle of per-cell scores in [0, 1] (cells of the source map,
// world cell (cx, cy) covers [cx·res, (cx+1)·res) × [cy·res, (cy+1)·res)), 0 outside.
// MaxPyramid level h holds, at cell (cx, cy), the maximum of level 0 over the
// 2^h × 2^h block of cells [cx, cx + 2^h) × [cy, cy + 2^h), so that the sum of level h
// under a scan's endpoints bounds the score of every translation of that block.
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose2.h"

#include "mapping/occupancy_grid.h"
#include "mapping/tiled_grid.h"

namespace pfslam {

struct ScoreRaster {
  int cx0 = 0, cy0 = 0;       // world cell of values[0]
  int width = 0, height = 0;  // cells
  double resolution = 0.05;   // metres per cell
  std::vector<float> values;  // row-major, width × height

  float at(int cx, int cy) const {
    const int u = cx - cx0, v = cy - cy0;
    if (u < 0 || v < 0 || u >= width || v >= height) return 0.0F;
    return values[static_cast<std::size_t>(v) * width + u];
  }
};

// The likelihood field of `grid` as scores: exp(−d²/(2σ²)) for a cell whose centre is d
// metres from the nearest occupied cell centre (d below the field's truncation), 0 beyond
// it and in unknown space (Thrun et al., Probabilistic Robotics §6.4). Covers the cells
// [cx0, cx0 + width) × [cy0, cy0 + height).
ScoreRaster likelihoodScores(const TiledGrid& grid, double sigma, int cx0, int cy0, int width,
                             int height);

// Revisit stamp of world cell (cx, cy): metres of odometry travelled when the robot was
// last near it (mapping/tiled_grid.h, mapping/revisit_stamps.h), +∞ where it never was.
using CellStamp = std::function<float(int cx, int cy)>;

// Zeroes every cell of `r` whose stamp is not below `before` (m): what is left is the old
// map, the part the robot was last near long ago (the loop closure's reference, Hess et
// al. ICRA 2016 §V: match against submaps finished long before, not the one being built).
void keepOldMap(ScoreRaster& r, const CellStamp& stampOf, double before);

// The old map of `grid` as scores: likelihoodScores() in the cells of tiles stamped
// before `before` (TiledGrid::stampOfCell), 0 elsewhere.
ScoreRaster oldMapScores(const TiledGrid& grid, double sigma, double before, int cx0, int cy0,
                         int width, int height);

// Every `stride`-th endpoint of `body` (body frame, metres) that, seen from `pose` (body →
// world), falls in a cell (floor(world / resolution)) stamped before `before`.
std::vector<Eigen::Vector2f> endpointsOnOldMap(const CellStamp& stampOf, double resolution,
                                               const std::vector<Eigen::Vector2f>& body,
                                               const Pose2& pose, int stride, double before);

// Mean of `r` under every `stride`-th endpoint of `body` (body frame, metres) seen from
// `pose` (body → world), each in the cell floor(world / resolution); 0 outside `r`.
double meanScoreAt(const ScoreRaster& r, const std::vector<Eigen::Vector2f>& body,
                   const Pose2& pose, int stride);

// The pf engine's map as scores: its smoothed binarised raster / 2 (1 on an occupied
// cell, ½ next to one, 0 elsewhere; OccupancyGrid::smoothedAt), read at each world
// cell's centre, over the same kind of rectangle.
ScoreRaster occupancyScores(const OccupancyGrid& grid, int cx0, int cy0, int width, int height);

// Fraction of `body`'s endpoints (seen from `pose`) on or next to an occupied cell of
// `grid` (smoothed raster > 0): how well the scan is explained at `pose`.
double nearOccupiedFraction(const OccupancyGrid& grid, const std::vector<Eigen::Vector2f>& body,
                            const Pose2& pose);

class MaxPyramid {
 public:
  // Levels 0 … levels−1 of `base` (level 0 is `base` itself).
  MaxPyramid(ScoreRaster base, int levels);

  int levels() const { return static_cast<int>(levels_.size()); }
  const ScoreRaster& level(int h) const { return levels_[static_cast<std::size_t>(h)]; }

 private:
  std::vector<ScoreRaster> levels_;
};

}  // namespace pfslam
