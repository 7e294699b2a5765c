#pragma once
// RobotModel: the geometry and calibration of the platform that recorded a dataset.
// Body frame: x forward, y left, z up, origin on the ground below the rear axle centre
// (or the robot centre, as each dataset documents). Extrinsics map sensor → body.
#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "geometry/pose2.h"

namespace pfslam {

enum class MotionSource {
  WheelsAndGyro,   // differential drive: encoders + IMU yaw rate or FOG
  Odometry,        // odometry-increment model (CARMEN, THOR)
};

struct PinholeIntrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  int width = 0, height = 0;
};

// Stereo calibration (KAIST): per-camera intrinsics + distortion, rectification and
// projection as OpenCV matrices (from the calibration YAML files).
struct StereoCalibration {
  cv::Mat leftK, leftD, leftR, leftP;
  cv::Mat rightK, rightD, rightR, rightP;
  int width = 0, height = 0;
  double baseline = 0.0;  // metres
};

struct RobotModel {
  std::string name;
  MotionSource motionSource = MotionSource::Odometry;

  // Wheels (differential drive).
  double metresPerTickLeft = 0.0;
  double metresPerTickRight = 0.0;
  double trackWidth = 0.0;  // metres, wheel centre to wheel centre

  // LiDAR → body (3D; the planar part is used for 2D mapping).
  Eigen::Isometry3d lidarToBody = Eigen::Isometry3d::Identity();
  // Height of the body origin above the ground when the robot stands (metres, THOR).
  double bodyHeight = 0.0;
  // Head → body and LiDAR → head offsets for a pan/tilt head (THOR); z in metres.
  double headAboveBody = 0.0;
  double lidarAboveHead = 0.0;

  // RGB-D camera (Kinect): optical frame (z forward, x right, y down) → body.
  std::optional<Eigen::Isometry3d> depthCameraToBody;
  std::optional<PinholeIntrinsics> depthIntrinsics;

  // Stereo (left camera optical frame → body).
  std::optional<Eigen::Isometry3d> stereoToBody;
  std::optional<StereoCalibration> stereo;

  // Planar LiDAR mount pose in the body frame (x, y, yaw of lidarToBody).
  Pose2 lidarPose2() const;
};

}  // namespace pfslam
