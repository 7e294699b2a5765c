#include "sim/rgbd_renderer.h"

#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "common/error.h"
#include "sim/sim_random.h"

namespace pfslam::sim {
namespace {

constexpr double kRgbScale = 526.37 / 585.051;

// A pinhole camera in the world: centre c, rotation r (optical → world), intrinsics.
struct WorldCamera {
  Eigen::Vector3d c;
  Eigen::Matrix3d r;
  double fx, fy, cx, cy;
};

// What a pixel's ray meets: `t` is the parameter along the unnormalised optical ray
// (x', y', 1), i.e. the depth along the optical axis.
struct Sample {
  bool valid = false;
  double t = 0.0;
  cv::Vec3b colour{0, 0, 0};
};

Sample castPixel(const SimWorld& world, const WorldCamera& cam, double u, double v,
                 double maxDepth) {
  const Eigen::Vector3d d =
      cam.r * Eigen::Vector3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
  const double h = std::hypot(d.x(), d.y());  // horizontal metres per unit t
  const double tFloor =
      d.z() < -1e-12 ? -cam.c.z() / d.z() : std::numeric_limits<double>::infinity();
  const double tLimit = std::min(tFloor, maxDepth);
  Sample s;
  if (h > 1e-12) {
    const RayHit hit = world.castRay(cam.c.head<2>(), d.head<2>() / h, tLimit * h);
    if (hit.hit) {
      const double t = hit.range / h;
      const double z = cam.c.z() + t * d.z();
      if (z > world.solidHeight(hit.col, hit.row)) return s;  // over an obstacle: unmodelled
      s.valid = true;
      s.t = t;
      s.colour = world.solidColour(hit.col, hit.row, z);
      return s;
    }
  }
  if (tFloor <= maxDepth) {
    s.valid = true;
    s.t = tFloor;
    const Eigen::Vector3d p = cam.c + tFloor * d;
    s.colour = world.floorColour(p.head<2>());
  }
  return s;
}

WorldCamera depthCamera(const RobotModel& robot, const Pose2& body) {
  const PinholeIntrinsics& k = *robot.depthIntrinsics;
  Eigen::Isometry3d bodyToWorld = Eigen::Isometry3d::Identity();
  bodyToWorld.linear() = Eigen::AngleAxisd(body.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  bodyToWorld.translation() = Eigen::Vector3d(body.x, body.y, 0.0);
  const Eigen::Isometry3d camToWorld = bodyToWorld * *robot.depthCameraToBody;
  return {camToWorld.translation(), camToWorld.linear(), k.fx, k.fy, k.cx, k.cy};
}

// The RGB camera implied by the ECE276A pixel mapping (see the header).
WorldCamera rgbCamera(const WorldCamera& depth) {
  const double fx = kRgbScale * depth.fx, fy = kRgbScale * depth.fy;
  const double baseline = 7877.07 * 1.03 / 585.051 / fx;
  return {depth.c + depth.r.col(0) * baseline,
          depth.r,
          fx,
          fy,
          kRgbScale * depth.cx + 19276.0 / 585.051,
          kRgbScale * depth.cy + 16662.0 / 585.051};
}

}  // namespace

RgbdImages renderRgbd(const SimWorld& world, const RobotModel& robot, const Pose2& bodyPose,
                      const SensorOptions& o, std::uint64_t seed, std::size_t frameIndex) {
  if (!robot.depthIntrinsics || !robot.depthCameraToBody) {
    throw ConfigError("sim RGB-D: the robot model has no depth camera");
  }
  const int width = robot.depthIntrinsics->width, height = robot.depthIntrinsics->height;
  const WorldCamera depthCam = depthCamera(robot, bodyPose);
  const WorldCamera rgbCam = rgbCamera(depthCam);
  RgbdImages out{cv::Mat(height, width, CV_16UC1), cv::Mat(height, width, CV_8UC3)};
  tbb::parallel_for(0, height, [&](int row) {
    SimRandom rng =
        makeStream(seed, SimStream::Kinect, (frameIndex << 12) ^ static_cast<std::uint64_t>(row));
    auto* disparity = out.disparity.ptr<std::uint16_t>(row);
    auto* rgb = out.rgb.ptr<cv::Vec3b>(row);
    for (int col = 0; col < width; ++col) {
      const Sample s = castPixel(world, depthCam, col, row, o.maxDepth);
      const double noise = rng.normal(o.disparityNoise);
      if (s.valid && s.t >= o.minDepth) {
        const double d = (3.31 - 1.03 / s.t) / 0.00304 + noise;
        disparity[col] = static_cast<std::uint16_t>(std::clamp(std::lround(d), 0L, 2046L));
      } else {
        disparity[col] = kNoDisparity;
      }
      rgb[col] = castPixel(world, rgbCam, col, row, 1e3).colour;
    }
  });
  return out;
}

}  // namespace pfslam::sim
