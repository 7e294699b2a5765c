#pragma once
// The simulated robot: the UCSD ECE276A differential-drive platform (data README):
// 0.0022 m per encoder tick, axle track 0.3937 m, Hokuyo UTM-30LX, Kinect.
// Body frame: x forward, y left, z up, origin on the floor below the robot centre
// (midway between the axles, the point that moves with the mean wheel speed).
#include "data/robot_model.h"

namespace pfslam::sim {

inline constexpr double kMetresPerTick = 0.0022;  // 0.254 m wheel, 360 ticks/rev (rounded)
inline constexpr double kTrackWidth = 0.3937;     // metres, wheel centre to wheel centre
inline constexpr double kLidarAhead = 0.1509;     // metres ahead of the robot centre
inline constexpr double kLidarHeight = 0.514;     // metres above the floor
inline constexpr int kKinectWidth = 640;
inline constexpr int kKinectHeight = 480;

// RobotModel of the simulated platform: motion from wheels and gyro, the LiDAR at
// (0.1509, 0, 0.514) m facing forward, the Kinect depth camera at (0.18, 0.005, 0.36) m
// with roll 0, pitch 0.36 rad (down), yaw 0.021 rad, intrinsics fx = fy = 585.05,
// cx = 315.84 (column), cy = 242.94 (row), 640×480 (see texture/kinect_model.h for the
// reading of the course's K).
RobotModel makeSimRobotModel();

}  // namespace pfslam::sim
