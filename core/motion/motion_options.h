#pragma once
// Motion-noise options. Both motion inputs become a relative pose in the particle's own
// frame (differential drive: the Euler step (τv, 0, τω), reports 001/004; odometry:
// the logged increment) which is then perturbed by
//  - additive Gaussian noise σx, σy (metres, particle frame) and σθ (radians) per
//    motion event, and
//  - motion-proportional noise of the odometry model (Thrun, Burgard, Fox:
//    Probabilistic Robotics, 2005, §5.4, sample_motion_model_odometry): the increment
//    is split into rot1, trans, rot2 with variances α1·rot² + α2·trans² (rotations)
//    and α3·trans² + α4·(rot1² + rot2²) (translation).
#include "common/option_schema.h"

namespace pfslam {

struct MotionOptions {
  double sigmaX = 0.0;      // m per motion event, along the particle's heading
  double sigmaY = 0.0;      // m per motion event, across it
  double sigmaTheta = 0.0;  // rad per motion event
  double alpha1 = 0.0;      // rotation noise from rotation (rad²/rad²)
  double alpha2 = 0.0;      // rotation noise from translation (rad²/m²)
  double alpha3 = 0.0;      // translation noise from translation (m²/m²)
  double alpha4 = 0.0;      // translation noise from rotation (m²/rad²)
  // Increments below both thresholds are "stationary": applied without noise, so
  // particles do not diffuse while the robot stands (report 002).
  double stationaryTranslation = 1e-4;  // m
  double stationaryRotation = 1e-4;     // rad
  // Increments shorter than this have no direction of travel: rot1 = 0 and the whole
  // turn is rot2 (as ROS amcl's odometry model, 1 cm). Read as atan2(δy, δx), the
  // millimetres a robot slips sideways while it turns on the spot would be a quarter
  // turn, and α1 would draw heading noise for it.
  double directionTranslation = 0.01;  // m
};

// The schema rows (keys relative to the "motion" object).
const OptionTable<MotionOptions>& motionOptionTable();
nlohmann::json toJson(const MotionOptions& options);

}  // namespace pfslam
