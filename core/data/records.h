#pragma once
// Sensor records, all on one dataset clock (seconds). Loaders convert raw units to
// these (metres, radians, rad/s, m/s²); frames are named on each field.
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "geometry/pose2.h"

namespace pfslam {

// Neck yaw and head pitch of a humanoid's LiDAR head (THOR), radians.
struct HeadAngles {
  double neckYaw = 0.0;
  double headPitch = 0.0;
};

// One planar LiDAR scan in the sensor frame: beam i points at
// angleMin + i·angleIncrement (radians, counter-clockwise, 0 = sensor x axis).
// ranges[i] in metres; a beam is valid when finite and within [rangeMin, rangeMax).
struct Scan {
  double t = 0.0;
  float angleMin = 0.0F;
  float angleIncrement = 0.0F;
  float rangeMin = 0.0F;
  float rangeMax = std::numeric_limits<float>::infinity();
  std::vector<float> ranges;
  // Odometry pose carried with the scan (CARMEN FLASER/ROBOTLASER1), in the odometry frame.
  std::optional<Pose2> odometry;
  // Head angles joined to this scan (THOR).
  std::optional<HeadAngles> head;

  float angle(std::size_t i) const { return angleMin + static_cast<float>(i) * angleIncrement; }
  bool valid(std::size_t i) const {
    const float r = ranges[i];
    return r == r && r >= rangeMin && r < rangeMax;  // r == r rejects NaN
  }
  std::size_t validCount() const;
};

// Wheel encoder reading: ticks counted since the previous reading (increments, not
// cumulative), per side. Metres per tick live in the RobotModel.
struct WheelTicks {
  double t = 0.0;
  double left = 0.0;
  double right = 0.0;
};

// IMU sample in the body frame: angular velocity (rad/s; z = yaw rate) and linear
// acceleration (m/s²).
struct ImuSample {
  double t = 0.0;
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d linearAcceleration = Eigen::Vector3d::Zero();
};

// Fibre-optic gyro increment since the previous sample: roll, pitch, yaw (rad).
struct FogSample {
  double t = 0.0;
  Eigen::Vector3d delta = Eigen::Vector3d::Zero();
};

// An odometry pose in the robot's odometry frame (CARMEN ODOM, integrated THOR delta_pose).
struct OdometryPose {
  double t = 0.0;
  Pose2 pose;
  double tv = 0.0;  // translational velocity, m/s (when logged)
  double rv = 0.0;  // rotational velocity, rad/s (when logged)
};

// Head/neck joint sample (THOR), radians.
struct JointSample {
  double t = 0.0;
  HeadAngles angles;
};

// One RGB-D frame (Kinect, ECE276A conventions): a disparity image and the RGB image
// nearest in time. Images are loaded lazily from the paths, or held in memory (sim).
struct RgbdFrame {
  double t = 0.0;          // disparity time stamp
  double rgbTime = 0.0;    // time stamp of the matched RGB image
  std::string disparityPath;
  std::string rgbPath;
  cv::Mat disparity;       // CV_16UC1 when in memory
  cv::Mat rgb;             // CV_8UC3, BGR order (OpenCV) when in memory
};

// One stereo pair (KAIST car): raw Bayer BG 8-bit images, loaded lazily.
struct StereoFrame {
  double t = 0.0;
  std::string leftPath;
  std::string rightPath;
  cv::Mat left;
  cv::Mat right;
};

}  // namespace pfslam
