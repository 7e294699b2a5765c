#include "motion/motion_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/angle.h"

namespace pfslam {

Pose2 motionIncrement(const MotionInput& input) {
  if (input.kind == MotionInput::Kind::DiffDrive) {
    return {input.tau * input.v, 0.0, input.tau * input.omega};
  }
  return input.delta;
}

bool isStationary(const Pose2& d, const MotionOptions& o) {
  return std::hypot(d.x, d.y) < o.stationaryTranslation && std::abs(d.theta) < o.stationaryRotation;
}

namespace {

// The size of a turn as the noise sees it: min(|a|, π − |a|). Thrun et al. (2005, Table
// 5.6) read rot1 = atan2(δy, δx), so a step backwards, or the sideways jitter of a robot
// turning in place, counts as a turn of up to π and draws σ = √α1·π of heading noise;
// read as a step the other way (ROS amcl's odometry model does the same), it turns by
// the small angle it really turned.
double noiseTurn(double a) {
  a = std::abs(wrapAngle(a));
  return std::min(a, std::numbers::pi - a);
}

}  // namespace

Pose2 sampleIncrement(const Pose2& d, const MotionOptions& o, RandomStream& random) {
  if (isStationary(d, o)) return d;
  const double trans = std::hypot(d.x, d.y);
  // For short translations the direction of travel is meaningless: rot1 = 0.
  const double rot1 = trans >= std::max(o.directionTranslation, o.stationaryTranslation)
                          ? std::atan2(d.y, d.x)
                          : 0.0;
  const double rot2 = wrapAngle(d.theta - rot1);
  const double r1 = noiseTurn(rot1), r2 = noiseTurn(rot2);
  const double sdRot1 = std::sqrt(o.alpha1 * r1 * r1 + o.alpha2 * trans * trans);
  const double sdTrans = std::sqrt(o.alpha3 * trans * trans + o.alpha4 * (r1 * r1 + r2 * r2));
  const double sdRot2 = std::sqrt(o.alpha1 * r2 * r2 + o.alpha2 * trans * trans);
  const double noisyRot1 = rot1 + sdRot1 * random.gaussian();
  const double noisyTrans = trans + sdTrans * random.gaussian();
  const double noisyRot2 = rot2 + sdRot2 * random.gaussian();
  Pose2 out{noisyTrans * std::cos(noisyRot1), noisyTrans * std::sin(noisyRot1),
            noisyRot1 + noisyRot2};
  out.x += o.sigmaX * random.gaussian();
  out.y += o.sigmaY * random.gaussian();
  out.theta = wrapAngle(out.theta + o.sigmaTheta * random.gaussian());
  return out;
}

}  // namespace pfslam
