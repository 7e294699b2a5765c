#pragma once
// Test support: the KAIST stereo calibration read straight from the dataset's param/
// folder (left_camera.yaml, right_camera.yaml with cv::FileStorage; Vehicle2Stereo.txt
// R and T: left camera optical frame → vehicle body).
#include <filesystem>

#include <Eigen/Geometry>

#include "data/robot_model.h"

namespace pfslam::test {

struct KaistStereoCalibration {
  StereoCalibration stereo;
  Eigen::Isometry3d leftToBody = Eigen::Isometry3d::Identity();
};

// Throws std::runtime_error when a file is missing or malformed.
KaistStereoCalibration readKaistStereoCalibration(const std::filesystem::path& paramDir);

}  // namespace pfslam::test
