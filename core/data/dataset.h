#pragma once
// Dataset: every stream of one recorded (or simulated) run on one clock, plus the
// robot's calibration and, when known, ground truth.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "data/records.h"
#include "data/robot_model.h"
#include "geometry/pose2.h"

namespace pfslam {

// Ground truth known for simulated runs.
struct GroundTruth {
  std::vector<TimedPose> poses;   // body pose in the world frame
  // True occupancy: CV_8UC1, 255 = occupied, 0 = free; row 0 at world y = originY,
  // rows grow with +y, columns with +x; cell size `resolution` metres.
  cv::Mat occupancy;
  // True floor colour, CV_8UC3 BGR, same geometry as `occupancy`.
  cv::Mat floorColour;
  double originX = 0.0, originY = 0.0, resolution = 0.05;
};

struct Dataset {
  std::string name;          // e.g. "intel", "ucsd-20", "sim-demo"
  std::string format;        // loader name, e.g. "carmen", "ece276a", "thor", "kaist", "sim"
  std::string sourcePath;
  RobotModel robot;

  std::vector<Scan> scans;
  std::vector<WheelTicks> wheelTicks;
  std::vector<ImuSample> imu;
  std::vector<FogSample> fog;
  std::vector<OdometryPose> odometry;
  std::vector<JointSample> joints;
  std::vector<RgbdFrame> rgbd;
  std::vector<StereoFrame> stereo;

  std::optional<GroundTruth> groundTruth;
  // Loader-specific facts for summaries (e.g. "laser.fov_deg" → "180").
  std::map<std::string, std::string> metadata;

  double startTime() const;  // earliest time stamp of any stream
  double endTime() const;    // latest time stamp of any stream
};

using DatasetPtr = std::shared_ptr<const Dataset>;

}  // namespace pfslam
