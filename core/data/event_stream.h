#pragma once
// The event stream: every stream of a Dataset merged in time order into what the
// engines consume (DESIGN.md, Data flow): a Motion event predicts, a Scan event
// updates, an Image event feeds texture mapping. Raw sensor units are turned into
// motion inputs here, once, so engines do not care which dataset they run on.
#include <cstddef>
#include <vector>

#include "data/dataset.h"
#include "geometry/pose2.h"

namespace pfslam {

// Motion between two instants.
//  - DiffDrive: linear speed v (m/s, body x, from averaged wheel distances) and yaw rate
//    omega (rad/s, from the gyro; FOG yaw deltas summed over the interval / tau) applied
//    for tau seconds with an Euler step (reports 001, 004).
//  - OdometryDelta: the relative pose between consecutive odometry readings, in the
//    frame of the earlier one (CARMEN, THOR).
struct MotionInput {
  enum class Kind { DiffDrive, OdometryDelta };
  Kind kind = Kind::OdometryDelta;
  double tau = 0.0;
  double v = 0.0;
  double omega = 0.0;
  Pose2 delta;
};

enum class EventKind { Motion, Scan, Rgbd, Stereo };

struct Event {
  double t = 0.0;
  EventKind kind = EventKind::Motion;
  std::size_t index = 0;  // into Dataset::scans / rgbd / stereo for those kinds
  MotionInput motion;     // for EventKind::Motion
};

struct EventStreamOptions {
  double startTime = -1e300;  // dataset clock, seconds; events before are dropped
  double endTime = 1e300;     // events after are dropped
  bool images = true;         // include Rgbd/Stereo events
  // CARMEN: use the odometry carried by each scan (exactly synchronised with it) rather
  // than the separate ODOM lines, when every scan has it.
  bool preferScanOdometry = true;
};

// Builds the time-ordered events of a dataset. Motion comes from the robot model's
// motion source: wheels + gyro (IMU yaw rate, or FOG deltas) or odometry poses (ODOM
// lines, or the odometry carried by each scan when there are none). Ties in time keep
// Motion before Scan before images.
std::vector<Event> buildEventStream(const Dataset& dataset, const EventStreamOptions& options = {});

}  // namespace pfslam
