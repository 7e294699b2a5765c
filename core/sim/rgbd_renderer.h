#pragma once
// Renders the Kinect RGB-D frames of the simulated robot in the ECE276A conventions
// (data README; texture/kinect_model.h): a 640×480 16-bit disparity image whose pixel
// d gives dd = −0.00304·d + 3.31 and depth = 1.03/dd along the optical axis, and a
// 640×480 BGR image in which disparity pixel (i = column, j = row) sees its colour at
// rgb_i = (526.37·i + 19276 − 7877.07·dd)/585.051, rgb_j = (526.37·j + 16662)/585.051.
//
// Those formulas are a pinhole RGB camera with focal length 526.37/585.051·f and a
// principal point 526.37/585.051·(cx, cy) + (19276, 16662)/585.051, offset along the
// depth camera's optical x axis by 7877.07·1.03/(585.051·526.37/585.051·fx) ≈ 0.0263 m;
// each image is ray cast per pixel from its own camera against the floor plane (z = 0)
// and the solids (walls with a height; the walls are cast once per frame for a fan of
// azimuths 0.02° apart, see rgbd_renderer.cpp). Disparity pixels without a return (no surface
// within maxDepth, nearer than minDepth) hold 2047, for which dd < 0 (invalid depth).
#include <cstdint>

#include <opencv2/core.hpp>

#include "data/robot_model.h"
#include "geometry/pose2.h"
#include "sim/sim_sensors.h"
#include "sim/sim_world.h"

namespace pfslam::sim {

inline constexpr std::uint16_t kNoDisparity = 2047;

struct RgbdImages {
  cv::Mat disparity;  // CV_16UC1
  cv::Mat rgb;        // CV_8UC3, BGR
};

// Renders one frame seen from `bodyPose` (world frame); noise from the stream
// (seed, frameIndex). Rows are rendered in parallel; the result does not depend on
// the number of threads.
RgbdImages renderRgbd(const SimWorld& world, const RobotModel& robot, const Pose2& bodyPose,
                      const SensorOptions& o, std::uint64_t seed, std::size_t frameIndex);

}  // namespace pfslam::sim
