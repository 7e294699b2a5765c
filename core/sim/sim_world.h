#pragma once
// SimWorld: the simulated indoor world rasterised at a fine resolution (0.025 m by
// default): solid cells (walls, pillars, furniture) with a height and a colour, a
// floor colour per cell, and a clearance field (distance to the nearest solid) that
// speeds up ray casting. Frames: world x/y in metres, z up from the floor (z = 0).
// Raster geometry as GroundTruth: row 0 at originY, rows grow with +y, columns with +x.
#include <cstdint>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "data/dataset.h"
#include "sim/sim_layout.h"

namespace pfslam::sim {

struct WorldOptions {
  double cellSize = 0.025;  // metres per raster cell
  double margin = 1.0;      // metres of free space around the building
};

// The first solid cell a horizontal ray enters.
struct RayHit {
  bool hit = false;
  double range = 0.0;  // metres from the origin to the cell boundary entered
  int col = -1, row = -1;
};

class SimWorld {
 public:
  explicit SimWorld(Layout layout, const WorldOptions& options = {});
  static SimWorld generate(std::uint64_t seed, const WorldOptions& options = {});

  const Layout& layout() const { return layout_; }
  double cellSize() const { return cell_; }
  double originX() const { return originX_; }
  double originY() const { return originY_; }
  int cols() const { return occupied_.cols; }
  int rows() const { return occupied_.rows; }

  bool solid(const Eigen::Vector2d& p) const;
  // Distance from p to the nearest solid (metres; a lower bound accurate to one cell).
  double clearance(const Eigen::Vector2d& p) const;
  // Casts a horizontal ray from `origin` along the unit vector `direction`, up to
  // `maxRange` metres: exact grid traversal (Amanatides & Woo, "A fast voxel traversal
  // algorithm", Eurographics 1987), skipping free space by the clearance field.
  RayHit castRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                 double maxRange) const;

  cv::Vec3b floorColour(const Eigen::Vector2d& p) const;
  // Colour of a solid's face at raster cell (col, row) and height z (metres): the
  // solid's colour with a darker skirting board below 0.1 m.
  cv::Vec3b solidColour(int col, int row, double z) const;
  double solidHeight(int col, int row) const;

  // True occupancy and floor colour rasters at `resolution` (an integer multiple of the
  // cell size): a coarse cell is occupied when any fine cell in it is; its floor colour
  // is the mean of its fine cells (black where occupied). Poses are left empty.
  GroundTruth groundTruth(double resolution) const;

 private:
  bool inside(int col, int row) const {
    return col >= 0 && row >= 0 && col < occupied_.cols && row < occupied_.rows;
  }
  void rasterise();

  Layout layout_;
  double cell_;
  double originX_ = 0.0, originY_ = 0.0;
  cv::Mat occupied_;   // CV_8UC1, 255 solid
  cv::Mat height_;     // CV_32FC1, solid height (metres), 0 on free cells
  cv::Mat solidBgr_;   // CV_8UC3, solid colour on solid cells
  cv::Mat floorBgr_;   // CV_8UC3, floor colour on every cell
  cv::Mat clearance_;  // CV_32FC1, cells from this cell's centre to the nearest solid centre
};

}  // namespace pfslam::sim
