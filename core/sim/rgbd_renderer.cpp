#include "sim/rgbd_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/error.h"
#include "common/parallel_for.h"
#include "geometry/angle.h"
#include "sim/sim_random.h"

namespace pfslam::sim {
namespace {

constexpr double kRgbScale = 526.37 / 585.051;
constexpr double kRgbMaxDepth = 30.0;  // metres: the RGB camera sees as far as the walls

// A pinhole camera in the world: centre c, rotation r (optical → world), intrinsics.
struct WorldCamera {
  Eigen::Vector3d c;
  Eigen::Matrix3d r;
  double fx, fy, cx, cy;
};

// The world direction of pixel (u, v)'s unnormalised optical ray (x', y', 1).
Eigen::Vector3d pixelRay(const WorldCamera& cam, double u, double v) {
  return cam.r * Eigen::Vector3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
}

// The walls seen from a camera's centre, cast once per frame for a fan of horizontal
// azimuths (0.02° apart) spanning every pixel's azimuth; a pixel then looks its wall up
// by azimuth instead of casting its own ray (the depth of an oblique wall is off by
// under 5 mm at 5 m, far below the Kinect's disparity quantisation).
class WallFan {
 public:
  static constexpr double kStep = degToRad(0.02);

  WallFan(const SimWorld& world, const WorldCamera& cam, int width, int height, double maxRange)
      : origin_(cam.c.head<2>()) {
    // Azimuth span of the image border rays (relative to the optical axis' azimuth).
    const Eigen::Vector3d axis = cam.r.col(2);
    axis0_ = std::atan2(axis.y(), axis.x());
    double lo = 0.0, hi = 0.0;
    for (int k = 0; k <= 40; ++k) {
      const double s = k / 40.0;
      for (const Eigen::Vector2d& px :
           {Eigen::Vector2d(s * width, 0), Eigen::Vector2d(s * width, height),
            Eigen::Vector2d(0, s * height), Eigen::Vector2d(width, s * height)}) {
        const double a = azimuth(pixelRay(cam, px.x(), px.y()));
        lo = std::min(lo, a);
        hi = std::max(hi, a);
      }
    }
    first_ = lo - 2 * kStep;
    const auto n = static_cast<std::size_t>((hi - lo) / kStep) + 5;
    hits_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double a = axis0_ + first_ + kStep * static_cast<double>(i);
      hits_[i] = world.castRay(origin_, {std::cos(a), std::sin(a)}, maxRange);
    }
  }
  // Azimuth of a world direction relative to the optical axis, radians in (−π, π].
  double azimuth(const Eigen::Vector3d& d) const {
    constexpr double kPi = 3.14159265358979323846;
    const double a = std::atan2(d.y(), d.x()) - axis0_;
    return a > kPi ? a - 2 * kPi : a <= -kPi ? a + 2 * kPi : a;
  }
  const RayHit& wall(const Eigen::Vector3d& d) const {
    const long i = std::lround((azimuth(d) - first_) / kStep);
    return hits_[static_cast<std::size_t>(std::clamp(i, 0L, static_cast<long>(hits_.size()) - 1))];
  }

 private:
  Eigen::Vector2d origin_;
  double axis0_ = 0.0, first_ = 0.0;
  std::vector<RayHit> hits_;
};

// What a pixel's ray meets: `t` is the parameter along the unnormalised optical ray
// (x', y', 1), i.e. the depth along the optical axis.
struct Sample {
  bool valid = false;
  double t = 0.0;
  cv::Vec3b colour{0, 0, 0};
};

Sample castPixel(const SimWorld& world, const WorldCamera& cam, const WallFan& fan,
                 const Eigen::Vector3d& d, double maxDepth) {
  const double h = std::hypot(d.x(), d.y());  // horizontal metres per unit t
  const double tFloor =
      d.z() < -1e-12 ? -cam.c.z() / d.z() : std::numeric_limits<double>::infinity();
  Sample s;
  const RayHit& hit = fan.wall(d);
  if (hit.hit && hit.range < std::min(tFloor, maxDepth) * h) {
    const double t = hit.range / h;
    const double z = cam.c.z() + t * d.z();
    if (z > world.solidHeight(hit.col, hit.row)) return s;  // over an obstacle: unmodelled
    s.valid = true;
    s.t = t;
    s.colour = world.solidColour(hit.col, hit.row, z);
    return s;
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
  // Horizontal reach of the fans: maxDepth along the optical axis is at most
  // maxDepth·|ray| metres away, |ray| ≤ 1.4 for this camera's field of view.
  const WallFan depthFan(world, depthCam, width, height, 1.5 * o.maxDepth);
  const WallFan rgbFan(world, rgbCam, width, height, 1.5 * kRgbMaxDepth);
  RgbdImages out{cv::Mat(height, width, CV_16UC1), cv::Mat(height, width, CV_8UC3)};
  parallelFor(0, static_cast<std::size_t>(height), 1, [&](std::size_t rowIndex) {
    const int row = static_cast<int>(rowIndex);
    SimRandom rng =
        makeStream(seed, SimStream::Kinect, (frameIndex << 12) ^ static_cast<std::uint64_t>(row));
    auto* disparity = out.disparity.ptr<std::uint16_t>(row);
    auto* rgb = out.rgb.ptr<cv::Vec3b>(row);
    // Rays are linear in the column: d(col) = d(0) + col·(d(1) − d(0)).
    const Eigen::Vector3d depth0 = pixelRay(depthCam, 0, row);
    const Eigen::Vector3d depthStep = pixelRay(depthCam, 1, row) - depth0;
    const Eigen::Vector3d rgb0 = pixelRay(rgbCam, 0, row);
    const Eigen::Vector3d rgbStep = pixelRay(rgbCam, 1, row) - rgb0;
    for (int col = 0; col < width; ++col) {
      const Sample s = castPixel(world, depthCam, depthFan, depth0 + col * depthStep, o.maxDepth);
      const double noise = rng.normal(o.disparityNoise);
      if (s.valid && s.t >= o.minDepth) {
        const double d = (3.31 - 1.03 / s.t) / 0.00304 + noise;
        disparity[col] = static_cast<std::uint16_t>(std::clamp(std::lround(d), 0L, 2046L));
      } else {
        disparity[col] = kNoDisparity;
      }
      rgb[col] = castPixel(world, rgbCam, rgbFan, rgb0 + col * rgbStep, kRgbMaxDepth).colour;
    }
  });
  return out;
}

}  // namespace pfslam::sim
