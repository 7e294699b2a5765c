#pragma once
// The wheel odometry a CARMEN robot logs (ODOM lines and the odometry pose in each laser
// line), simulated from the true motion: the true body-frame increment over each
// 1/rate-second interval is corrupted by
//  - a translation scale error (tyre radius), relative;
//  - a heading scale error (effective track width), relative;
//  - a curvature bias (left/right tyre mismatch): rad of heading per metre driven;
//  - wheel slip during in-place turns: an extra relative heading error per turn
//    (odometry over-reports the turn: the wheels spin further than the robot turns);
//  - white noise on translation (relative) and heading (rad per √m driven, plus a
//    part per √rad turned).
// The errors are integrated into odometry poses (odometry frame = the world frame at
// t = 0, so the first odometry pose is the true start pose, the identity).
#include <cstdint>
#include <vector>

#include "geometry/pose2.h"
#include "sim/sim_path.h"

namespace pfslam::sim {

struct OdometryErrors {
  double translationScale = 0.0;   // relative: measured = (1 + s)·true
  double headingScale = 0.0;       // relative
  double curvatureBias = 0.0;      // rad per metre driven
  double translationNoise = 0.01;  // relative std per interval
  double headingNoise = 0.002;     // rad per √m driven
  double turnNoise = 0.002;        // rad per √rad turned
  double rate = 100.0;             // Hz of the integration
};

// Extra relative heading error while the robot turns in place during [t0, t1] (path time).
struct TurnSlip {
  double t0 = 0.0, t1 = 0.0;
  double slip = 0.0;
};

// Odometry poses at `rate` Hz over the path, path time (t = k / rate).
std::vector<TimedPose> simulateOdometry(const SimPath& path, const OdometryErrors& errors,
                                        const std::vector<TurnSlip>& slips, std::uint64_t seed);

// The odometry pose at path time t, interpolated linearly between the two nearest samples
// (headings unwrapped between them).
Pose2 odometryAt(const std::vector<TimedPose>& odometry, double t);

}  // namespace pfslam::sim
