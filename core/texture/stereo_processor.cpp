#include "texture/stereo_processor.h"

#include <cmath>
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace pfslam {

struct StereoProcessor::Impl {
  TextureOptions options;
  cv::Size size, scaledSize;
  cv::Mat leftMap1, leftMap2, rightMap1, rightMap2;
  cv::Mat content;  // scaled size: 255 inside the rectified left image, eroded by a block
  double focal = 0.0, cx = 0.0, cy = 0.0, baseline = 0.0;
  Eigen::Matrix3d rectifiedToCamera = Eigen::Matrix3d::Identity();
  cv::Ptr<cv::StereoMatcher> matcher;
};

namespace {

bool has3x3(const cv::Mat& m) {
  return m.rows == 3 && m.cols == 3;
}
bool has3x4(const cv::Mat& m) {
  return m.rows == 3 && m.cols == 4;
}

void requireCalibration(const StereoCalibration& c) {
  if (!has3x3(c.leftK) || !has3x3(c.rightK)) {
    throw DataError("stereo calibration: expected 3×3 camera_matrix for both cameras");
  }
  if (c.width <= 0 || c.height <= 0) {
    throw DataError("stereo calibration: expected a positive image_width and image_height");
  }
}

cv::Ptr<cv::StereoMatcher> makeMatcher(const TextureOptions& o) {
  if (o.stereoMatcher == TextureOptions::StereoMatcher::Bm) {
    auto bm = cv::StereoBM::create(o.stereoNumDisparities, std::max(5, o.stereoBlockSize));
    bm->setUniquenessRatio(10);
    bm->setSpeckleWindowSize(100);
    bm->setSpeckleRange(2);
    bm->setTextureThreshold(10);
    return bm;
  }
  // SGBM (Hirschmüller 2008) with the usual smoothness penalties P1 = 8·b², P2 = 32·b²
  // for one grey channel and block size b. The 3-way mode is both faster and denser on
  // asphalt than the 5-direction mode (KAIST sample road: 97 % vs 76 % valid); it
  // splits the image into overlapping stripes, one per OpenCV thread.
  const int b = o.stereoBlockSize;
  auto sgbm = cv::StereoSGBM::create(0, o.stereoNumDisparities, b, 8 * b * b, 32 * b * b, 1, 0, 10,
                                     100, 2, cv::StereoSGBM::MODE_SGBM_3WAY);
  return sgbm;
}

}  // namespace

StereoProcessor::StereoProcessor(const StereoCalibration& c, const TextureOptions& o)
    : impl_(std::make_unique<Impl>()) {
  requireCalibration(c);
  Impl& m = *impl_;
  m.options = o;
  m.size = cv::Size(c.width, c.height);
  cv::Mat r1 = c.leftR, r2 = c.rightR, p1 = c.leftP, p2 = c.rightP;
  if (!has3x3(r1) || !has3x3(r2) || !has3x4(p1) || !has3x4(p2)) {
    if (!(c.baseline > 0.0)) throw DataError("stereo calibration: expected a positive baseline");
    // Rectify from intrinsics alone: the right camera b metres along the left camera's +x.
    cv::Mat q;
    const cv::Mat t = (cv::Mat_<double>(3, 1) << -c.baseline, 0.0, 0.0);
    cv::stereoRectify(c.leftK, c.leftD, c.rightK, c.rightD, m.size, cv::Mat::eye(3, 3, CV_64F), t,
                      r1, r2, p1, p2, q, cv::CALIB_ZERO_DISPARITY, 0);
  }
  cv::initUndistortRectifyMap(c.leftK, c.leftD, r1, p1, m.size, CV_16SC2, m.leftMap1, m.leftMap2);
  cv::initUndistortRectifyMap(c.rightK, c.rightD, r2, p2, m.size, CV_16SC2, m.rightMap1,
                              m.rightMap2);
  cv::Mat p1d, p2d, r1d;
  p1.convertTo(p1d, CV_64F);
  p2.convertTo(p2d, CV_64F);
  r1.convertTo(r1d, CV_64F);
  const double s = o.stereoScale;
  m.scaledSize = cv::Size(static_cast<int>(std::lround(c.width * s)),
                          static_cast<int>(std::lround(c.height * s)));
  // Pixel centres map as u' = (u + ½)·s − ½ under area resampling.
  m.focal = p1d.at<double>(0, 0) * s;
  m.cx = (p1d.at<double>(0, 2) + 0.5) * s - 0.5;
  m.cy = (p1d.at<double>(1, 2) + 0.5) * s - 0.5;
  // Right projection P2 = [f 0 cx −f·b; …]: the baseline, or the calibration's when absent.
  const double tx = p2d.at<double>(0, 3);
  m.baseline = tx != 0.0 ? -tx / p2d.at<double>(0, 0) : c.baseline;
  if (!(m.baseline > 0.0)) throw DataError("stereo calibration: expected a positive baseline");
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.rectifiedToCamera(i, j) = r1d.at<double>(j, i);  // Rᵀ
  }
  m.matcher = makeMatcher(o);
  // Rectification leaves black bands where no camera pixel maps; matches there are noise.
  cv::Mat full;
  cv::remap(cv::Mat(m.size, CV_8UC1, cv::Scalar(255)), full, m.leftMap1, m.leftMap2,
            cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::resize(full, m.content, m.scaledSize, 0, 0, cv::INTER_AREA);
  m.content = m.content == 255;
  const int b = o.stereoBlockSize;
  cv::erode(m.content, m.content, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(b, b)));
}

StereoProcessor::~StereoProcessor() = default;
StereoProcessor::StereoProcessor(StereoProcessor&&) noexcept = default;
StereoProcessor& StereoProcessor::operator=(StereoProcessor&&) noexcept = default;

cv::Mat StereoProcessor::debayer(const cv::Mat& raw) {
  if (raw.type() == CV_8UC3) return raw;
  if (raw.type() != CV_8UC1) {
    throw DataError("stereo image: expected 8-bit Bayer (1 channel) or BGR (3 channels)");
  }
  cv::Mat bgr;
  cv::cvtColor(raw, bgr, cv::COLOR_BayerRG2BGR);
  return bgr;
}

RectifiedStereo StereoProcessor::compute(const cv::Mat& leftRaw, const cv::Mat& rightRaw) const {
  const Impl& m = *impl_;
  for (const cv::Mat* img : {&leftRaw, &rightRaw}) {
    if (img->size() != m.size) {
      throw DataError("stereo image: expected " + std::to_string(m.size.width) + "×" +
                      std::to_string(m.size.height) + " (calibration size), got " +
                      std::to_string(img->cols) + "×" + std::to_string(img->rows));
    }
  }
  cv::Mat leftRect, rightRect, leftGrey, rightGrey;
  cv::remap(debayer(leftRaw), leftRect, m.leftMap1, m.leftMap2, cv::INTER_LINEAR);
  cv::remap(debayer(rightRaw), rightRect, m.rightMap1, m.rightMap2, cv::INTER_LINEAR);
  RectifiedStereo out;
  if (m.scaledSize != m.size) {
    cv::resize(leftRect, out.leftColour, m.scaledSize, 0, 0, cv::INTER_AREA);
    cv::resize(rightRect, rightRect, m.scaledSize, 0, 0, cv::INTER_AREA);
  } else {
    out.leftColour = leftRect;
  }
  cv::cvtColor(out.leftColour, leftGrey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(rightRect, rightGrey, cv::COLOR_BGR2GRAY);
  cv::Mat fixedPoint;  // CV_16S, disparity × 16; invalid = (minDisparity − 1)·16
  m.matcher->compute(leftGrey, rightGrey, fixedPoint);
  fixedPoint.convertTo(out.disparity, CV_32F, 1.0 / 16.0);
  out.disparity.setTo(0.0F, m.content == 0);
  out.content = m.content;
  out.focal = m.focal;
  out.cx = m.cx;
  out.cy = m.cy;
  out.baseline = m.baseline;
  out.rectifiedToCamera = m.rectifiedToCamera;
  return out;
}

ColouredPoints stereoBodyPoints(const RectifiedStereo& s, const Eigen::Isometry3d& leftToBody,
                                const TextureOptions& o) {
  ColouredPoints out;
  const Eigen::Matrix3f r = (leftToBody.linear() * s.rectifiedToCamera).cast<float>();
  const Eigen::Vector3f t = leftToBody.translation().cast<float>();
  const auto fb = static_cast<float>(s.focal * s.baseline);
  const auto f = static_cast<float>(s.focal), cx = static_cast<float>(s.cx),
             cy = static_cast<float>(s.cy);
  const auto zMin = static_cast<float>(o.minDepth), zMax = static_cast<float>(o.maxDepth);
  const int step = o.pixelStride;
  for (int v = 0; v < s.disparity.rows; v += step) {
    const float* d = s.disparity.ptr<float>(v);
    const cv::Vec3b* c = s.leftColour.ptr<cv::Vec3b>(v);
    for (int u = 0; u < s.disparity.cols; u += step) {
      if (!(d[u] > 0.0F)) continue;
      const float z = fb / d[u];  // z = f·b/d
      if (z < zMin || z > zMax) continue;
      const Eigen::Vector3f p((static_cast<float>(u) - cx) * z / f,
                              (static_cast<float>(v) - cy) * z / f, z);
      out.points.push_back(r * p + t);
      out.colours.push_back(c[u]);
    }
  }
  return out;
}

ColouredPoints keepFloor(const ColouredPoints& in, const TextureOptions& o) {
  ColouredPoints out;
  const auto lo = static_cast<float>(o.floorHeightMin), hi = static_cast<float>(o.floorHeightMax);
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    const float z = in.points[i].z();
    if (z < lo || z > hi) continue;
    out.points.push_back(in.points[i]);
    out.colours.push_back(in.colours[i]);
  }
  return out;
}

}  // namespace pfslam
