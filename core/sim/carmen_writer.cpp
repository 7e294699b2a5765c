#include "sim/carmen_writer.h"

#include <charconv>
#include <cmath>
#include <ostream>
#include <string>

#include "common/atomic_file.h"
#include "common/error.h"
#include "geometry/angle.h"

namespace pfslam::sim {
namespace {

// Appends the shortest text that parses back to `v` (std::to_chars), then a space.
template <typename T>
void put(std::string& line, T v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  line.append(buf, r.ptr);
  line.push_back(' ');
}

void putPose(std::string& line, const Pose2& p) {
  put(line, p.x);
  put(line, p.y);
  put(line, p.theta);
}

// The CARMEN tail: ipc_timestamp hostname logger_timestamp.
void putTail(std::string& line, double t, const std::string& host) {
  put(line, t);
  line += host;
  line.push_back(' ');
  put(line, t);
  line.back() = '\n';
}

Pose2 mountOf(const RobotModel& r) {
  return r.lidarPose2();
}

void checkFlaser(const Dataset& d) {
  const Pose2 m = mountOf(d.robot);
  if (std::abs(m.y) > 1e-12 || std::abs(m.theta) > 1e-12) {
    throw ConfigError(
        "CARMEN writer: FLASER cannot carry a lateral laser offset or yaw; "
        "write ROBOTLASER1");
  }
  const double fov = degToRad(180.0);
  for (const Scan& s : d.scans) {
    const std::size_t n = s.ranges.size();
    const double steps = n % 2 == 0 ? static_cast<double>(n) : static_cast<double>(n - 1);
    if (n < 2 || s.angleMin != static_cast<float>(-0.5 * fov) ||
        s.angleIncrement != static_cast<float>(fov / steps)) {
      throw ConfigError("CARMEN writer: scan at t = " + std::to_string(s.t) +
                        " does not follow the FLASER convention (180° from -90°); "
                        "write ROBOTLASER1");
    }
  }
}

void flaserLine(std::string& line, const Scan& s, const Pose2& mount, const std::string& host) {
  line = "FLASER ";
  put(line, s.ranges.size());
  for (float r : s.ranges) put(line, r);
  putPose(line, *s.odometry * mount);
  putPose(line, *s.odometry);
  putTail(line, s.t, host);
}

void robotLaserLine(std::string& line, const Scan& s, const Pose2& mount, const std::string& host) {
  const std::size_t n = s.ranges.size();
  const double start = s.angleMin;
  const double fov = static_cast<double>(s.angleIncrement) * static_cast<double>(n - 1);
  line = "ROBOTLASER1 0 ";
  put(line, start);
  put(line, fov);
  put(line, static_cast<double>(s.angleIncrement));
  put(line, static_cast<double>(s.rangeMax));
  line += "0.01 0 ";
  put(line, n);
  for (float r : s.ranges) put(line, r);
  line += "0 ";
  putPose(line, *s.odometry * mount);
  putPose(line, *s.odometry);
  line += "0 0 0 0 0 ";
  putTail(line, s.t, host);
}

void odomLine(std::string& line, const OdometryPose& o, const std::string& host) {
  line = "ODOM ";
  putPose(line, o.pose);
  put(line, o.tv);
  put(line, o.rv);
  put(line, 0.0);
  putTail(line, o.t, host);
}

}  // namespace

void writeCarmenLog(const Dataset& d, const std::filesystem::path& file,
                    const CarmenWriteOptions& options) {
  if (d.scans.empty()) throw ConfigError("CARMEN writer: the dataset has no scans");
  for (const Scan& s : d.scans) {
    if (!s.odometry) {
      throw ConfigError("CARMEN writer: scan at t = " + std::to_string(s.t) +
                        " carries no odometry pose");
    }
  }
  if (!options.robotLaser) checkFlaser(d);
  const Pose2 mount = mountOf(d.robot);
  writeFileAtomically(file, [&](std::ostream& out) {
    std::string line = "# " + d.name + ": written by pfslam (core/sim/carmen_writer)\n";
    out << line;
    line = "PARAM robot_frontlaser_offset ";
    put(line, mount.x);
    line.back() = '\n';
    out << line;
    line = "PARAM robot_front_laser_max ";
    put(line, static_cast<double>(d.scans.front().rangeMax));
    line.back() = '\n';
    out << line;
    std::size_t i = 0, j = 0;
    while (i < d.odometry.size() || j < d.scans.size()) {
      const bool odomNext =
          j == d.scans.size() || (i < d.odometry.size() && d.odometry[i].t <= d.scans[j].t);
      if (odomNext) {
        odomLine(line, d.odometry[i++], options.hostname);
      } else if (options.robotLaser) {
        robotLaserLine(line, d.scans[j++], mount, options.hostname);
      } else {
        flaserLine(line, d.scans[j++], mount, options.hostname);
      }
      out << line;
    }
  });
}

}  // namespace pfslam::sim
