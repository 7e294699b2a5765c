#pragma once
// StereoProcessor: raw Bayer stereo pair (KAIST car) → rectified left colour image and
// disparity (report 002, §III-H). Steps: debayer; rectify with the calibration's
// rectification R and projection P (OpenCV/ROS camera YAML; stereoRectify from K, D and
// the baseline when they are absent); scale; disparity with cv::StereoSGBM (or
// cv::StereoBM); depth z = f·b/d; points x = (u − cx)·z/f, y = (v − cy)·z/f.
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "data/robot_model.h"
#include "texture/texture_options.h"

namespace pfslam {

// One rectified pair at the matching scale.
struct RectifiedStereo {
  cv::Mat leftColour;  // CV_8UC3 BGR, rectified left image
  cv::Mat disparity;   // CV_32FC1, pixels; <= 0 where no match was found or outside `content`
  cv::Mat content;     // CV_8UC1, 255 where the rectified left image has pixels of the camera
  double focal = 0.0;  // rectified focal length, pixels (fx = fy)
  double cx = 0.0, cy = 0.0;
  double baseline = 0.0;  // metres
  // Rotation from the rectified left frame to the (unrectified) left optical frame, Rᵀ.
  Eigen::Matrix3d rectifiedToCamera = Eigen::Matrix3d::Identity();
};

// Points with their colours (same order, same length).
struct ColouredPoints {
  std::vector<Eigen::Vector3f> points;
  std::vector<cv::Vec3b> colours;
};

class StereoProcessor {
 public:
  // Throws DataError when the calibration is incomplete (no K, no size, no baseline).
  StereoProcessor(const StereoCalibration& calibration, const TextureOptions& options);
  ~StereoProcessor();
  StereoProcessor(StereoProcessor&&) noexcept;
  StereoProcessor& operator=(StereoProcessor&&) noexcept;

  // Raw 8-bit Bayer (BGGR: row 0 = B G B G…) → BGR. OpenCV names Bayer patterns after the
  // second row's 2nd and 3rd pixels, so this mosaic is its COLOR_BayerRG2BGR (checked on
  // the KAIST sample: red tail lights, orange cones). CV_8UC3 input is returned as is.
  static cv::Mat debayer(const cv::Mat& raw);

  // Debayers, rectifies, scales and matches one pair (raw Bayer or BGR, calibration size).
  RectifiedStereo compute(const cv::Mat& leftRaw, const cv::Mat& rightRaw) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Every pixelStride-th valid pixel of `stereo` as a point in the body frame (left
// optical frame → body by `leftToBody`), with depth in [minDepth, maxDepth].
ColouredPoints stereoBodyPoints(const RectifiedStereo& stereo, const Eigen::Isometry3d& leftToBody,
                                const TextureOptions& options);
// Keeps the points whose body z lies in [floorHeightMin, floorHeightMax].
ColouredPoints keepFloor(const ColouredPoints& points, const TextureOptions& options);

}  // namespace pfslam
