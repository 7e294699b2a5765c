#pragma once
// Pose2: an element of SE(2), (x, y) in metres and theta in radians, mapping points of
// the child frame into the parent frame: p_parent = R(theta) p_child + (x, y).
#include <Eigen/Core>

namespace pfslam {

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  // Composition a ⊕ b: b expressed in a's frame, returned in a's parent frame.
  Pose2 operator*(const Pose2& b) const;
  // Inverse element: this * inverse() == identity.
  Pose2 inverse() const;
  // Maps a point from this pose's frame into the parent frame.
  Eigen::Vector2d transformPoint(const Eigen::Vector2d& p) const;
  // The relative motion from `from` to `to`, expressed in `from`'s frame: from⁻¹ · to.
  static Pose2 between(const Pose2& from, const Pose2& to);

  Eigen::Matrix3d matrix() const;
  bool operator==(const Pose2&) const = default;
};

// A pose at a time (seconds, dataset clock).
struct TimedPose {
  double t = 0.0;
  Pose2 pose;
};

// Linear interpolation of position and shortest-arc interpolation of heading;
// s in [0, 1].
Pose2 interpolate(const Pose2& a, const Pose2& b, double s);

}  // namespace pfslam
