#pragma once
// A route driven with in-place turns instead of filleted corners: the robot drives each
// straight leg with a trapezoidal speed profile (accelerate, cruise, brake to rest),
// turns on the spot at every corner with a trapezoidal yaw-rate profile whose peak is
// drawn per turn, and halfway along a leg may stop for a 360° spin or a look back
// (180° and back). This is the `fast-turns` stress scenario's motion: yaw rates of
// 90–180°/s that a scan-to-scan odometry prior cannot follow. Time in seconds from 0,
// world frame, metres/radians; integrated at `step`.
#include <vector>

#include <Eigen/Core>

#include "sim/sim_path.h"
#include "sim/sim_random.h"

namespace pfslam::sim {

struct TurningPathOptions {
  double speed = 0.6;              // m/s cruise on the legs
  double accel = 0.6;              // m/s², speeding up and braking
  double yawAccel = 10.0;          // rad/s², ramping the turn rate up and down
  double minTurnRate = 1.5707963;  // rad/s (90°/s): lowest peak yaw rate of a turn
  double maxTurnRate = 3.1415927;  // rad/s (180°/s): highest peak yaw rate of a turn
  double spinChance = 0.6;         // probability of a stop-and-spin halfway along a leg
  double pause = 0.3;              // seconds at rest before and after each turn
  double standStill = 1.0;         // seconds at rest at both ends
  double step = 0.001;             // seconds
};

// One in-place turn: [t0, t1] in path time, the signed angle turned (rad) and the peak
// yaw rate (rad/s, positive).
struct InPlaceTurn {
  double t0 = 0.0, t1 = 0.0;
  double angle = 0.0;
  double peakRate = 0.0;
};

struct TurningPath {
  SimPath path;
  std::vector<InPlaceTurn> turns;
};

// Drives the closed `route` (corner points, first == last, legs of at least 0.5 m)
// from its first point, heading along the first leg, turning in place at each corner.
// Random choices (peak rates, spins) come from `rng`.
TurningPath driveWithInPlaceTurns(const std::vector<Eigen::Vector2d>& route,
                                  const TurningPathOptions& options, SimRandom& rng);

}  // namespace pfslam::sim
