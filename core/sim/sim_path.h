#pragma once
// SimPath: the robot's true motion through the world. A reference path is built from
// the layout's route (straight corridor centre lines joined by circular fillets); a
// unicycle (differential drive) follows it with pure pursuit (Coulter, "Implementation
// of the pure pursuit path tracking algorithm", CMU-RI-TR-92-01, 1992), its speed
// limited in turns by a lateral acceleration bound and its speed and yaw rate changed
// with bounded accelerations, integrated at 1 kHz. The robot stands still for a second
// at the start and at the end. Time in seconds from 0, world frame, metres/radians.
#include <vector>

#include <Eigen/Core>

#include "geometry/pose2.h"

namespace pfslam::sim {

// Longest run the simulator drives (seconds): keeps the 1 kHz true states and the
// sensor records within a few hundred megabytes.
inline constexpr double kMaxDuration = 1200.0;

struct PathOptions {
  double cruiseSpeed = 0.35;     // m/s on straight corridor segments
  double maxLateralAccel = 0.2;  // m/s²: speed in a turn of radius r is ≤ sqrt(a·r)
  double maxAccel = 0.3;         // m/s²
  double maxYawAccel = 1.5;      // rad/s²
  double cornerRadius = 0.6;     // metres, fillet radius at the route's corners
  double lookahead = 0.5;        // metres, pure-pursuit look-ahead distance
  double duration = 0.0;         // seconds; 0 = once round the route, stopping at its end
  double standStill = 1.0;       // seconds at rest before moving and after stopping
  double step = 0.001;           // seconds, integration step
};

// True state at one instant. `distance` is the signed path length driven so far and
// `heading` the unwrapped heading (so wheel travel is distance ∓ heading·track/2).
struct PathState {
  double t = 0.0;
  double x = 0.0, y = 0.0;
  double heading = 0.0;   // radians, unwrapped
  double v = 0.0;         // m/s, body x
  double omega = 0.0;     // rad/s
  double distance = 0.0;  // metres
};

class SimPath {
 public:
  // Drives the closed `route` (corner points, first == last) as described above.
  static SimPath drive(const std::vector<Eigen::Vector2d>& route, const PathOptions& options);
  // A path from states sampled every `step` seconds from t = 0 (as drive() makes them;
  // other motion generators, e.g. turning_path.h, build theirs and wrap them here).
  static SimPath fromStates(std::vector<PathState> states, double step);

  double duration() const { return states_.back().t; }
  double length() const { return states_.back().distance; }
  // The state at time t (clamped to [0, duration]), linearly interpolated.
  PathState at(double t) const;
  Pose2 pose(double t) const;
  const std::vector<PathState>& states() const { return states_; }
  // Length of the reference path (metres, one trip round the route).
  double referenceLength() const { return referenceLength_; }

 private:
  std::vector<PathState> states_;
  double step_ = 0.001;
  double referenceLength_ = 0.0;
};

}  // namespace pfslam::sim
