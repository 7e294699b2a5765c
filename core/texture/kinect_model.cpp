#include "texture/kinect_model.h"

namespace pfslam {

KinectRays::KinectRays(const PinholeIntrinsics& k, const Eigen::Isometry3d& cameraToBody, int width,
                       int height, int stride)
    : width_(width), height_(height), stride_(stride) {
  const Eigen::Matrix3f r = cameraToBody.linear().cast<float>();
  origin_ = cameraToBody.translation().cast<float>();
  rays_.reserve(static_cast<std::size_t>((width / stride + 1) * (height / stride + 1)));
  for (int v = 0; v < height; v += stride) {
    for (int u = 0; u < width; u += stride) {
      // Optical frame: x right, y down, z forward; unit depth.
      const Eigen::Vector3f optical(static_cast<float>((u - k.cx) / k.fx),
                                    static_cast<float>((v - k.cy) / k.fy), 1.0F);
      const cv::Point2d rgb0 = kinectRgbPixel(u, v, 0.0);
      rays_.push_back({u, v, r * optical, static_cast<float>(rgb0.x), static_cast<float>(rgb0.y)});
    }
  }
}

}  // namespace pfslam
