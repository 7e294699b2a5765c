#pragma once
// OccupancyGrid: a log-odds occupancy map that grows when the robot leaves it
// (Thrun et al., Probabilistic Robotics §9.2; reports 000–004).
// Frames: world metres; cell (col, row) covers [originX + col·res, +res) ×
// [originY + row·res, +res); row 0 at the lowest y. Besides the float log-odds the grid
// keeps a binarised copy (1 = occupied, p > occupiedThreshold) as a uint8 raster with a
// zero border of kRasterPad cells on every side, so scan matching can read fixed-size
// windows around any endpoint near the map without bounds checks.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "data/map_images.h"
#include "geometry/pose2.h"
#include "mapping/mapping_options.h"
#include "mapping/prepared_scan.h"

namespace pfslam {

enum class CellState { Free, Unknown, Occupied };

class OccupancyGrid {
 public:
  static constexpr int kRasterPad = 64;  // cells of zero border around the raster

  explicit OccupancyGrid(const MappingOptions& options = {},
                         const Eigen::Vector2d& centre = {0.0, 0.0});

  double resolution() const { return resolution_; }
  double originX() const { return originX_; }
  double originY() const { return originY_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Increases by one with every change of the cells or the geometry.
  std::uint64_t revision() const { return revision_; }

  // Cell of a world point (may lie outside the grid).
  Eigen::Vector2i cellOf(double x, double y) const;
  bool contains(int col, int row) const {
    return col >= 0 && row >= 0 && col < width_ && row < height_;
  }
  float logOdds(int col, int row) const { return logOdds_[index(col, row)]; }
  double probability(int col, int row) const;
  CellState state(int col, int row) const;

  // Adds `delta` to one cell (clamped) and refreshes its binarised value.
  void addLogOdds(int col, int row, float delta);
  // Grows the grid (by the grow margin, in whole cells, existing cells unchanged) until
  // the world box [minX, maxX] × [minY, maxY] fits.
  void ensureContains(double minX, double minY, double maxX, double maxY);

  // Integrates a prepared scan seen from `bodyPose` (world frame): −logOddsMiss along
  // every ray (Bresenham, endpoint excluded), +logOddsHit at every hit endpoint;
  // clear rays only subtract. Grows the grid first when needed.
  void integrate(const PreparedScan& scan, const Pose2& bodyPose);

  // Binarised raster: row-major, rasterStride() bytes per row, cell (col, row) at
  // rasterCell(col, row); border cells are 0.
  const std::uint8_t* raster() const { return raster_.data(); }
  int rasterStride() const { return width_ + 2 * kRasterPad; }
  int rasterRows() const { return height_ + 2 * kRasterPad; }
  std::size_t rasterCell(int col, int row) const {
    return static_cast<std::size_t>(row + kRasterPad) * rasterStride() + (col + kRasterPad);
  }

  // Smoothed binarised raster (same layout as raster()): 2 for an occupied cell, 1 for a
  // cell next to one (8-neighbourhood), 0 elsewhere — the binary map convolved with a
  // small tent, so that correlation scores fall off over a cell instead of stepping
  // (a cheap likelihood field, Thrun et al., Probabilistic Robotics §6.4). Kept up to
  // date incrementally when a cell's binary value flips.
  const std::uint8_t* smoothedRaster() const { return smoothed_.data(); }

  // A copy for views and export.
  GridImage toImage() const;

 private:
  std::size_t index(int col, int row) const { return static_cast<std::size_t>(row) * width_ + col; }
  void resize(int newCol0, int newRow0, int newWidth, int newHeight);  // ResourceError on bad_alloc
  void resizeCells(int newCol0, int newRow0, int newWidth, int newHeight);
  void integrateRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool hit);
  // Adds `delta` (±1) to the occupied-neighbour counts around raster index `at` and
  // refreshes their smoothed values.
  void updateNeighbourhood(std::size_t at, int delta);
  void rebuildSmoothed();

  MappingOptions options_;
  double resolution_;
  double originX_ = 0.0, originY_ = 0.0;
  int width_ = 0, height_ = 0;
  float occupiedLogOdds_;  // logit(occupiedThreshold)
  float freeLogOdds_;      // logit(freeThreshold)
  std::vector<float> logOdds_;
  std::vector<std::uint8_t> raster_;
  std::vector<std::uint8_t> occupiedAround_;  // occupied cells in each cell's 3×3 block
  std::vector<std::uint8_t> smoothed_;
  std::uint64_t revision_ = 0;
};

}  // namespace pfslam
