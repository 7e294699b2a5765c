#pragma once
// Parser of single CARMEN log lines (data/README.md, carmen/): ODOM, FLASER,
// ROBOTLASER1 and PARAM; other message types and '#' comments are recognised and
// skipped. Pure function of the line text (fuzzed in fuzz/fuzz_carmen_line.cpp).
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/pose2.h"

namespace pfslam {

struct CarmenOdom {
  double t = 0.0;  // ipc_timestamp, s
  Pose2 pose;      // odometry frame, m / rad
  double tv = 0.0, rv = 0.0, accel = 0.0;
};

// A laser message. FLASER carries no geometry (startAngle/fov/maxRange stay NaN and
// are filled in by the loader); ROBOTLASER1 does.
struct CarmenLaser {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  double t = 0.0;
  bool robotLaser = false;              // ROBOTLASER1
  double startAngle = kUnknown;         // rad
  double fov = kUnknown;                // rad
  double angularResolution = kUnknown;  // rad
  double maxRange = kUnknown;           // m
  std::vector<float> ranges;
  Pose2 laserPose;  // FLASER x y theta / ROBOTLASER1 laser_x laser_y laser_theta
  Pose2 odomPose;   // FLASER odom_x… / ROBOTLASER1 robot_x robot_y robot_theta
};

struct CarmenParam {
  std::string name;
  std::string value;
};

enum class CarmenLineKind { Skip, Odom, Laser, Param };

// Reusable output buffers (the laser's range vector keeps its capacity between lines).
struct CarmenRecord {
  CarmenOdom odom;
  CarmenLaser laser;
  CarmenParam param;
};

// Parses one line (no trailing newline). Returns what it held and fills the matching
// member of `out`. Throws DataError "<what was expected>" (without file/line: the
// caller prefixes them) for a malformed ODOM/FLASER/ROBOTLASER1/PARAM line: too few
// fields, a non-numeric token, a beam count that does not match, a negative or −inf
// range, a non-finite pose or time stamp. NaN ranges are kept (invalid beam), +inf
// ranges are kept (no return).
CarmenLineKind parseCarmenLine(std::string_view line, CarmenRecord& out);

}  // namespace pfslam
