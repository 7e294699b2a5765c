#pragma once
// UCSD ECE276A / UPenn ESE650 differential-drive robot (data/README.md, ucsd_pr2/):
// EncodersNN.npz, ImuNN.npz, HokuyoNN.npz, KinectNN.npz and dataRGBD/ images in one
// folder. Missing streams are allowed (recorded in metadata "missing_streams"); a
// folder with none of them is an error.
//
// Body frame: x forward, y left, z up, origin on the floor below the robot centre
// (midway between the axles, 0.149 m ahead of the rear axle). In it the Hokuyo sits
// at (0.1509, 0, 0.514) m (0.30 m ahead of the rear axle) and the Kinect depth camera
// at (0.18, 0.005, 0.36) m, roll 0, pitch 0.36 rad, yaw 0.021 rad; intrinsics
// fx = fy = 585.05, cx = 315.84 (column), cy = 242.94 (row), 640×480, the convention of
// core/texture and core/sim (texture/kinect_model.h).
//
// Values: encoder counts must be integers, time stamps finite and non-decreasing,
// IMU values finite. LiDAR ranges: NaN → invalid beam (kept), +inf or ≥ range_max →
// no return, below range_min → invalid; negative or −inf ranges → DataError.
#include "io/loader.h"

namespace pfslam {

class Ece276aLoader : public Loader {
 public:
  static constexpr double kMetresPerTick = 0.0022;  // π·0.254 m / 360 ticks
  static constexpr double kTrackWidth = 0.3937;     // m, wheel centre to wheel centre
  static constexpr double kGravity = 9.80665;       // m/s² per g

  std::string name() const override { return "ece276a"; }
  int canRead(const std::string& path) const override;
  Dataset load(const std::string& path, const LoadOptions& options, const ProgressFn& progress,
               std::stop_token stop) const override;
};

}  // namespace pfslam
