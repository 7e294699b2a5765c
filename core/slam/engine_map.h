#pragma once
// EngineMap: the occupancy grid an engine builds, plus what both engines share around
// it: the scan being integrated, the trajectory (one pose per scan) and the cached
// GridImage of its snapshots (copied only when the grid changed since the last one and
// reused while a snapshot holds it).
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "data/dataset.h"
#include "filter/motion_gate.h"
#include "mapping/occupancy_grid.h"
#include "mapping/prepared_scan.h"
#include "slam/slam_options.h"
#include "slam/snapshot.h"

namespace pfslam {

class EngineMap {
 public:
  // `rasters`: GridRasters::None for a map nothing is matched against (dead reckoning's).
  explicit EngineMap(const SlamOptions& options, GridRasters rasters = GridRasters::Kept);

  void reset();
  // Prepares scan `index` of `dataset` into preparedScan().
  const PreparedScan& prepare(const Dataset& dataset, std::size_t index);
  const PreparedScan& preparedScan() const { return scan_; }
  // Appends (t, bodyPose) to the trajectory and integrates the prepared scan at
  // `bodyPose` — every scan, or with MappingOptions::updateDistance/updateAngle only
  // after that much motion since the last integrated scan (the gate of filter/motion_gate.h
  // fed with the displacement from that scan's pose). Returns whether it integrated.
  bool integrate(double t, const Pose2& bodyPose);
  // The same, with `reportedPose` appended to the trajectory instead of `bodyPose` (pf's
  // filter.estimateRadius: the scan is integrated at the best particle, the reported
  // pose is the mean of the particles near it).
  bool integrate(double t, const Pose2& bodyPose, const Pose2& reportedPose);
  // Appends (t, bodyPose) to the trajectory without a scan (a dataset without LiDAR:
  // dead reckoning's path is still drawn and written).
  void addPose(double t, const Pose2& bodyPose);

  const OccupancyGrid& grid() const { return grid_; }
  const std::vector<TimedPose>& trajectory() const { return trajectory_; }
  // Fills the map-related fields of a snapshot (grid, trajectory, scan in world frame).
  void fillSnapshot(Snapshot& snapshot, const Pose2& bodyPose) const;

 private:
  SlamOptions options_;
  GridRasters rasters_;
  OccupancyGrid grid_;
  PreparedScan scan_;
  std::vector<TimedPose> trajectory_;
  std::size_t scans_ = 0;                // scans prepared and passed to integrate()
  std::optional<Pose2> lastIntegrated_;  // pose of the last scan put into the grid
  MotionGate gate_;
  // The last snapshot's grid, while a snapshot still holds it (the engine keeps no copy).
  mutable std::weak_ptr<const GridImage> image_;
  mutable std::uint64_t imageRevision_ = ~std::uint64_t{0};
};

}  // namespace pfslam
