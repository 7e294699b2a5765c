#pragma once
// Motion models (DESIGN.md, motion/): differential drive and odometry increments, both
// expressed as a relative pose in the robot's frame and composed onto each particle.
#include "data/event_stream.h"
#include "filter/random_stream.h"
#include "geometry/pose2.h"
#include "motion/motion_options.h"

namespace pfslam {

// The relative motion of one input in the robot's frame at the start of the interval.
// DiffDrive: Euler step over τ — x += τ·v·cos θ, y += τ·v·sin θ, θ += τ·ω — which is the
// composition pose ⊕ (τv, 0, τω). OdometryDelta: the logged increment itself.
Pose2 motionIncrement(const MotionInput& input);

// Noise-free prediction: pose ⊕ increment.
inline Pose2 predictPose(const Pose2& pose, const Pose2& increment) {
  return pose * increment;
}

// True when the increment is below the stationary thresholds.
bool isStationary(const Pose2& increment, const MotionOptions& options);

// Draws a noisy increment: odometry model (rot1, trans, rot2) with α1–α4, then the
// additive σx, σy, σθ (Probabilistic Robotics §5.4). Stationary increments are
// returned unchanged.
Pose2 sampleIncrement(const Pose2& increment, const MotionOptions& options, RandomStream& random);

}  // namespace pfslam
