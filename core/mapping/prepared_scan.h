#pragma once
// A scan reduced to what mapping and scan matching use: beam endpoints in the body
// frame (metres), after range limits, decimation, the sensor → body transform and, for a
// pan/tilt head (THOR), ground-hit removal.
#include <vector>

#include <Eigen/Core>

#include "data/records.h"
#include "data/robot_model.h"
#include "mapping/mapping_options.h"

namespace pfslam {

struct PreparedScan {
  Eigen::Vector2f origin = Eigen::Vector2f::Zero();  // sensor position, body frame
  std::vector<Eigen::Vector2f> hits;                 // endpoints of returns, body frame
  std::vector<Eigen::Vector2f> clearRays;            // no-return beams cut at the clear distance
  void clear() {
    hits.clear();
    clearRays.clear();
  }
};

// Fills `out` (reusing its storage). With `scan.head` set, each point p of the LiDAR
// frame goes to the body as Rz(neckYaw)·Ry(headPitch)·(p + lidarAboveHead·z) +
// headAboveBody·z and is dropped when bodyHeight + z ≤ groundHeight (reports 000, 003);
// otherwise the planar mount RobotModel::lidarPose2() is applied.
void prepareScan(const Scan& scan, const RobotModel& robot, const ScanOptions& options,
                 PreparedScan& out);

}  // namespace pfslam
