#include "mapping/prepared_scan.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace pfslam {
namespace {

// The head transform of a pan/tilt LiDAR: LiDAR frame → body frame (3D).
Eigen::Isometry3d headTransform(const HeadAngles& head, const RobotModel& robot) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(0.0, 0.0, robot.headAboveBody));
  t.rotate(Eigen::AngleAxisd(head.neckYaw, Eigen::Vector3d::UnitZ()));
  t.rotate(Eigen::AngleAxisd(head.headPitch, Eigen::Vector3d::UnitY()));
  t.translate(Eigen::Vector3d(0.0, 0.0, robot.lidarAboveHead));
  return t;
}

}  // namespace

void prepareScan(const Scan& scan, const RobotModel& robot, const ScanOptions& o,
                 PreparedScan& out) {
  out.clear();
  const float maxRange = std::min(static_cast<float>(o.maxRange), scan.rangeMax);
  const float minRange = std::max(static_cast<float>(o.minRange), scan.rangeMin);
  const bool useHead = scan.head.has_value();
  const Eigen::Isometry3d head =
      useHead ? headTransform(*scan.head, robot) : Eigen::Isometry3d::Identity();
  const Pose2 mount = robot.lidarPose2();
  const auto toBody = [&](double r, double a, bool checkGround, bool& keep) -> Eigen::Vector2f {
    const Eigen::Vector2d local(r * std::cos(a), r * std::sin(a));
    keep = true;
    if (!useHead) return mount.transformPoint(local).cast<float>();
    const Eigen::Vector3d p = head * Eigen::Vector3d(local.x(), local.y(), 0.0);
    if (checkGround && o.removeGround && robot.bodyHeight + p.z() <= o.groundHeight) keep = false;
    return p.head<2>().cast<float>();
  };
  bool keep = true;
  out.origin = toBody(0.0, 0.0, false, keep);
  const std::size_t stride = static_cast<std::size_t>(o.beamStride);
  for (std::size_t i = 0; i < scan.ranges.size(); i += stride) {
    const float r = scan.ranges[i];
    if (!(r >= minRange)) continue;  // NaN, negative or too short
    const double a = scan.angle(i);
    if (r < maxRange) {
      const Eigen::Vector2f p = toBody(r, a, true, keep);
      if (keep) out.hits.push_back(p);
    } else if (o.noReturnClearDistance > 0.0) {
      const Eigen::Vector2f p =
          toBody(std::min<double>(o.noReturnClearDistance, maxRange), a, false, keep);
      out.clearRays.push_back(p);
    }
  }
}

}  // namespace pfslam
