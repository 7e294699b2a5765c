#include "texture/texture_mapper.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "texture/image_loading.h"
#include "texture/kinect_model.h"
#include "texture/stereo_processor.h"
#include "texture/texture_grid.h"

namespace pfslam {
namespace {

// A floor point in the body frame (metres) with its colour.
struct FloorSample {
  float x = 0.0F, y = 0.0F;
  cv::Vec3b bgr;
};

}  // namespace

struct TextureMapper::Impl {
  Impl(const TextureOptions& o, const RobotModel& r)
      : options(o), robot(r), grid(o.resolution, o.blend, o.growMargin) {}

  // Body → world at `pose`, grows the grid to cover the samples, blends them in.
  std::size_t commit(const Pose2& pose);
  void collectRgbd(const cv::Mat& disparity, const cv::Mat& rgb);

  TextureOptions options;
  RobotModel robot;
  TextureGrid grid;
  std::optional<KinectRays> rays;
  std::optional<StereoProcessor> stereo;
  std::vector<FloorSample> samples;
  mutable std::shared_ptr<const TextureImage> cache;
};

std::size_t TextureMapper::Impl::commit(const Pose2& pose) {
  if (samples.empty()) return 0;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  double xMin = 1e300, yMin = 1e300, xMax = -1e300, yMax = -1e300;
  std::vector<cv::Point2d> world(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double bx = samples[k].x, by = samples[k].y;
    world[k] = {pose.x + c * bx - s * by, pose.y + s * bx + c * by};
    xMin = std::min(xMin, world[k].x);
    xMax = std::max(xMax, world[k].x);
    yMin = std::min(yMin, world[k].y);
    yMax = std::max(yMax, world[k].y);
  }
  grid.cover(xMin, yMin, xMax, yMax);
  grid.beginFrame();
  for (std::size_t k = 0; k < samples.size(); ++k) grid.add(world[k].x, world[k].y, samples[k].bgr);
  cache.reset();
  return grid.cellsWritten();
}

void TextureMapper::Impl::collectRgbd(const cv::Mat& disparity, const cv::Mat& rgb) {
  samples.clear();
  const Eigen::Vector3f o = rays->origin();
  const auto zMin = static_cast<float>(options.minDepth),
             zMax = static_cast<float>(options.maxDepth);
  const auto hMin = static_cast<float>(options.floorHeightMin);
  const auto hMax = static_cast<float>(options.floorHeightMax);
  for (const KinectRays::Ray& ray : rays->rays()) {
    const float dd = kinectDd(disparity.at<std::uint16_t>(ray.v, ray.u));
    if (!(dd > 0.0F)) continue;
    const float z = 1.03F / dd;  // depth, metres
    if (z < zMin || z > zMax) continue;
    const float h = o.z() + z * ray.direction.z();  // height above the ground (body z)
    if (h < hMin || h > hMax) continue;
    const int cu = static_cast<int>(std::floor(ray.rgbU0 - KinectRays::kRgbShiftPerDd * dd + 0.5F));
    const int cv = static_cast<int>(std::floor(ray.rgbV + 0.5F));
    if (cu < 0 || cv < 0 || cu >= rgb.cols || cv >= rgb.rows) continue;
    samples.push_back(
        {o.x() + z * ray.direction.x(), o.y() + z * ray.direction.y(), rgb.at<cv::Vec3b>(cv, cu)});
  }
}

TextureMapper::TextureMapper(const TextureOptions& options, const RobotModel& robot)
    : impl_(std::make_unique<Impl>(options, robot)) {}
TextureMapper::~TextureMapper() = default;
TextureMapper::TextureMapper(TextureMapper&&) noexcept = default;
TextureMapper& TextureMapper::operator=(TextureMapper&&) noexcept = default;

std::size_t TextureMapper::integrateRgbd(const RgbdFrame& frame, const Pose2& bodyPose) {
  Impl& m = *impl_;
  if (!m.robot.depthCameraToBody || !m.robot.depthIntrinsics) {
    throw DataError("RGB-D frame: the robot model '" + m.robot.name +
                    "' has no depth-camera calibration (depthCameraToBody, depthIntrinsics)");
  }
  const cv::Mat disparity = loadImage(frame.disparity, frame.disparityPath, cv::IMREAD_UNCHANGED,
                                      CV_16UC1, "disparity image");
  const cv::Mat rgb = loadImage(frame.rgb, frame.rgbPath, cv::IMREAD_COLOR, CV_8UC3, "RGB image");
  const int stride = m.options.pixelStride;
  if (!m.rays || !m.rays->matches(disparity.cols, disparity.rows, stride)) {
    m.rays.emplace(*m.robot.depthIntrinsics, *m.robot.depthCameraToBody, disparity.cols,
                   disparity.rows, stride);
  }
  m.collectRgbd(disparity, rgb);
  return m.commit(bodyPose);
}

std::size_t TextureMapper::integrateStereo(const StereoFrame& frame, const Pose2& bodyPose) {
  Impl& m = *impl_;
  if (!m.robot.stereo || !m.robot.stereoToBody) {
    throw DataError("stereo frame: the robot model '" + m.robot.name +
                    "' has no stereo calibration (stereo, stereoToBody)");
  }
  const auto load = [](const cv::Mat& mem, const std::string& path, const char* role) {
    const int type = mem.type() == CV_8UC3 && !mem.empty() ? CV_8UC3 : CV_8UC1;
    return loadImage(mem, path, cv::IMREAD_UNCHANGED, type, role);
  };
  const cv::Mat left = load(frame.left, frame.leftPath, "left stereo image");
  const cv::Mat right = load(frame.right, frame.rightPath, "right stereo image");
  if (!m.stereo) m.stereo.emplace(*m.robot.stereo, m.options);
  const RectifiedStereo rect = m.stereo->compute(left, right);
  const ColouredPoints floor =
      keepFloor(stereoBodyPoints(rect, *m.robot.stereoToBody, m.options), m.options);
  m.samples.clear();
  for (std::size_t k = 0; k < floor.points.size(); ++k) {
    m.samples.push_back({floor.points[k].x(), floor.points[k].y(), floor.colours[k]});
  }
  return m.commit(bodyPose);
}

std::shared_ptr<const TextureImage> TextureMapper::image() const {
  if (impl_->grid.empty()) return nullptr;
  if (!impl_->cache) impl_->cache = impl_->grid.image();
  return impl_->cache;
}

const TextureOptions& TextureMapper::options() const {
  return impl_->options;
}

}  // namespace pfslam
