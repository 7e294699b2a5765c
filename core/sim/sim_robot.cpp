#include "sim/sim_robot.h"

namespace pfslam::sim {

RobotModel makeSimRobotModel() {
  RobotModel r;
  r.name = "ECE276A differential drive (simulated)";
  r.motionSource = MotionSource::WheelsAndGyro;
  r.metresPerTickLeft = kMetresPerTick;
  r.metresPerTickRight = kMetresPerTick;
  r.trackWidth = kTrackWidth;
  r.lidarToBody = Eigen::Isometry3d::Identity();
  r.lidarToBody.translation() = Eigen::Vector3d(kLidarAhead, 0.0, kLidarHeight);
  // Optical frame (x right, y down, z forward) → a camera body frame (x forward, y left,
  // z up), then roll/pitch/yaw (Z-Y-X) and the mounting offset.
  Eigen::Matrix3d opticalToCamera;
  opticalToCamera << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Matrix3d rpy = (Eigen::AngleAxisd(0.021, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.36, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(0.0, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.linear() = rpy * opticalToCamera;
  camera.translation() = Eigen::Vector3d(0.18, 0.005, 0.36);
  r.depthCameraToBody = camera;
  PinholeIntrinsics k;
  k.fx = 585.05;
  k.fy = 585.05;
  k.cx = 315.84;
  k.cy = 242.94;
  k.width = kKinectWidth;
  k.height = kKinectHeight;
  r.depthIntrinsics = k;
  return r;
}

}  // namespace pfslam::sim
