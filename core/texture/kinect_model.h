#pragma once
// The Kinect RGB-D model of the UCSD ECE276A / UPenn ESE650 robot (course documents;
// data/README.md). Pixel indices: i = column = u (0…639, x right), j = row = v (0…479,
// y down). This is the reading the course's own sample code uses (u = column with
// cx = 315.84, v = row with cy = 242.94, and the disparity-dependent RGB shift applied
// along u, the Kinect's horizontal IR–RGB baseline). The K matrix printed in the course
// text lists 242.94 first, i.e. in (row, column) order; PinholeIntrinsics::cx is always
// the column coordinate, so RobotModel::depthIntrinsics must hold cx = 315.84, cy = 242.94.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "data/robot_model.h"

namespace pfslam {

// dd = −0.00304·d + 3.31 for the 16-bit disparity pixel value d.
inline double kinectDd(double d) {
  return -0.00304 * d + 3.31;
}
// Depth along the optical axis, metres: 1.03 / dd (valid only when dd > 0).
inline double kinectDepth(double dd) {
  return 1.03 / dd;
}
// The disparity value that yields `depth` metres (inverse of the two above; not an integer).
inline double kinectDisparityForDepth(double depth) {
  return (3.31 - 1.03 / depth) / 0.00304;
}
// The RGB pixel (column, row) matching disparity pixel (i = column, j = row):
// rgb_i = (526.37·i + 19276 − 7877.07·dd)/585.051, rgb_j = (526.37·j + 16662)/585.051.
inline cv::Point2d kinectRgbPixel(double i, double j, double dd) {
  return {(526.37 * i + 19276.0 - 7877.07 * dd) / 585.051, (526.37 * j + 16662.0) / 585.051};
}

// Per-pixel rays of the depth camera, computed once per camera and image size: for every
// pixelStride-th pixel, the body-frame direction R_bc·K⁻¹·(u, v, 1) so that the body point
// at depth z is origin + z·direction, and the disparity-independent part of its RGB pixel.
class KinectRays {
 public:
  KinectRays(const PinholeIntrinsics& k, const Eigen::Isometry3d& cameraToBody, int width,
             int height, int stride);

  struct Ray {
    int u = 0, v = 0;           // disparity pixel (column, row)
    Eigen::Vector3f direction;  // body frame, per metre of depth
    float rgbU0 = 0.0F;         // (526.37·u + 19276)/585.051: RGB column before the dd shift
    float rgbV = 0.0F;          // (526.37·v + 16662)/585.051: RGB row
  };
  const std::vector<Ray>& rays() const { return rays_; }
  const Eigen::Vector3f& origin() const { return origin_; }  // camera centre, body frame
  bool matches(int width, int height, int stride) const {
    return width == width_ && height == height_ && stride == stride_;
  }
  // RGB column = rgbU0 − kRgbShiftPerDd·dd  (7877.07 / 585.051).
  static constexpr float kRgbShiftPerDd = static_cast<float>(7877.07 / 585.051);

 private:
  std::vector<Ray> rays_;
  Eigen::Vector3f origin_;
  int width_, height_, stride_;
};

}  // namespace pfslam
