#pragma once
// Floor colours of the simulated world: each floor area is painted with a pattern
// (tiles with grout, checker board, stripes, wooden planks, a round rug) laid out from
// the area's lower-left corner, with periods of 0.3–0.8 m so that a texture map at
// 0.05 m per cell shows them clearly.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "sim/sim_layout.h"

namespace pfslam::sim {

// The BGR colour of the floor at world point `p` (metres) inside `area`.
cv::Vec3b floorColourAt(const FloorArea& area, const Eigen::Vector2d& p);

}  // namespace pfslam::sim
