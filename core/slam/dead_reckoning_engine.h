#pragma once
// DeadReckoningEngine ("dr"): integrates the motion inputs without noise and maps every
// scan at its own pose, so its map and trajectory can be compared with the particle
// filter's on the same events (reports 003, 004: dead reckoning first). On a dataset
// without scans (encoders + IMU only) the trajectory gets one pose every
// kPoseIntervalS of dataset time instead of one per scan.
#include "slam/engine_map.h"
#include "slam/slam_engine.h"

namespace pfslam {

class DeadReckoningEngine : public SlamEngine {
 public:
  explicit DeadReckoningEngine(const SlamOptions& options);

  static constexpr double kPoseIntervalS = 0.1;  // seconds, datasets without scans

  std::string name() const override { return "dr"; }
  void reset(DatasetPtr dataset) override;
  StepStats step(const Event& event) override;
  SnapshotPtr snapshot() const override;

  const Pose2& pose() const { return pose_; }
  const EngineMap& map() const { return map_; }

 private:
  SlamOptions options_;
  DatasetPtr dataset_;
  EngineMap map_;
  Pose2 pose_;
  std::size_t steps_ = 0;
  double lastPoseT_ = -1e300;  // dataset time of the last pose kept without a scan
  StepStats last_;
};

}  // namespace pfslam
