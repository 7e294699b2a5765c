#include "geometry/pose2.h"

#include <cmath>

#include "geometry/angle.h"

namespace pfslam {

Pose2 Pose2::operator*(const Pose2& b) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * b.x - s * b.y, y + s * b.x + c * b.y, wrapAngle(theta + b.theta)};
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {-c * x - s * y, s * x - c * y, wrapAngle(-theta)};
}

Eigen::Vector2d Pose2::transformPoint(const Eigen::Vector2d& p) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
}

Pose2 Pose2::between(const Pose2& from, const Pose2& to) { return from.inverse() * to; }

Eigen::Matrix3d Pose2::matrix() const {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix3d m;
  m << c, -s, x, s, c, y, 0, 0, 1;
  return m;
}

Pose2 interpolate(const Pose2& a, const Pose2& b, double s) {
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y),
          wrapAngle(a.theta + s * wrapAngle(b.theta - a.theta))};
}

}  // namespace pfslam
