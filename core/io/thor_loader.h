#pragma once
// THOR humanoid (UPenn ECE276A WI20 / ESE650; data/README.md, thor/): a folder with
// train_lidarN.mat (variable `lidar`: a 1×N struct array, or a cell array of 1×1
// structs, each with `t`, `scan` 1×1081 and `delta_pose` 1×3 — or `pose` 1×3 when the
// file carries absolute odometry) and train_jointN.mat (`head_angles` 2×N [neck yaw;
// head pitch] rad, `ts` 1×N s). Each scan gets the head angles of the nearest joint
// sample; odometry poses integrate delta_pose as increments in the odometry frame
// (pose_k = Σ_{i≤k} delta_pose_i, the course's convention).
//
// Body frame: origin at the centre of mass, 0.93 m above the ground; head 0.33 m above
// it, LiDAR 0.15 m above the head (lidarToBody for zero head angles).
// Scan: 1081 beams, −135°…135° in 0.25° steps, 0.1–30 m (Hokuyo UTM-30LX). NaN ranges
// are invalid beams (kept); negative ranges and non-monotonic time stamps → DataError.
#include "io/loader.h"

namespace pfslam {

class ThorLoader : public Loader {
 public:
  static constexpr std::size_t kBeams = 1081;
  static constexpr double kBodyHeight = 0.93, kHeadAboveBody = 0.33, kLidarAboveHead = 0.15;

  std::string name() const override { return "thor"; }
  int canRead(const std::string& path) const override;
  Dataset load(const std::string& path, const LoadOptions& options, const ProgressFn& progress,
               std::stop_token stop) const override;
};

}  // namespace pfslam
