#include "io/dataset_summary.h"

#include <cstdio>
#include <sstream>

#include "geometry/angle.h"

namespace pfslam {
namespace {

template <typename Records>
void addStream(std::vector<StreamSummary>& out, const char* name, const Records& r) {
  if (r.empty()) return;
  StreamSummary s;
  s.name = name;
  s.count = r.size();
  s.startTime = r.front().t;
  s.endTime = r.back().t;
  const double span = s.endTime - s.startTime;
  s.rateHz = span > 0.0 ? static_cast<double>(s.count - 1) / span : 0.0;
  out.push_back(s);
}

LidarSummary summarizeLidar(const std::vector<Scan>& scans) {
  LidarSummary l;
  const Scan& s = scans.front();
  l.beams = s.ranges.size();
  l.fovDeg = radToDeg(static_cast<double>(s.angleIncrement) *
                      static_cast<double>(l.beams > 0 ? l.beams - 1 : 0));
  l.angleMinDeg = radToDeg(s.angleMin);
  l.rangeMin = s.rangeMin;
  l.rangeMax = s.rangeMax;
  std::size_t valid = 0, total = 0;
  for (const Scan& scan : scans) {
    valid += scan.validCount();
    total += scan.ranges.size();
  }
  l.validFraction = total > 0 ? static_cast<double>(valid) / static_cast<double>(total) : 0.0;
  return l;
}

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

std::string pose3(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d p = t.translation();
  const double yaw = std::atan2(t.linear()(1, 0), t.linear()(0, 0));
  return fmt("(%.4f, %.4f, %.4f) m, yaw %.2f deg", p.x(), p.y(), p.z(), radToDeg(yaw));
}

// Camera optical frame (z forward): translation and the direction of the optical axis.
std::string cameraPose(const Eigen::Isometry3d& t) {
  const Eigen::Vector3d p = t.translation(), z = t.linear().col(2);
  return fmt("(%.4f, %.4f, %.4f) m, ", p.x(), p.y(), p.z()) +
         fmt("optical axis (%.3f, %.3f, %.3f)", z.x(), z.y(), z.z());
}

std::vector<std::pair<std::string, std::string>> calibration(const RobotModel& r) {
  std::vector<std::pair<std::string, std::string>> c;
  c.emplace_back("robot", r.name);
  c.emplace_back("motion source",
                 r.motionSource == MotionSource::WheelsAndGyro ? "wheels + gyro" : "odometry");
  if (r.metresPerTickLeft > 0.0) {
    c.emplace_back("metres per tick (left, right)",
                   fmt("%.7f, %.7f", r.metresPerTickLeft, r.metresPerTickRight));
    c.emplace_back("track width", fmt("%.5f m", r.trackWidth));
  }
  c.emplace_back("lidar to body", pose3(r.lidarToBody));
  if (r.bodyHeight > 0.0) {
    c.emplace_back("body height / head above body / lidar above head",
                   fmt("%.2f / %.2f / %.2f m", r.bodyHeight, r.headAboveBody, r.lidarAboveHead));
  }
  if (r.depthCameraToBody) c.emplace_back("depth camera to body", cameraPose(*r.depthCameraToBody));
  if (r.depthIntrinsics) {
    const auto& k = *r.depthIntrinsics;
    c.emplace_back("depth intrinsics (fx, fy, cx, cy)",
                   fmt("%.2f, %.2f, %.2f, %.2f", k.fx, k.fy, k.cx, k.cy));
  }
  if (r.stereoToBody) c.emplace_back("stereo (left) to body", cameraPose(*r.stereoToBody));
  if (r.stereo) {
    c.emplace_back("stereo image, baseline", fmt("%.0f x %.0f px, %.4f m", r.stereo->width,
                                                 r.stereo->height, r.stereo->baseline));
  }
  return c;
}

}  // namespace

DatasetSummary summarizeDataset(const Dataset& d) {
  DatasetSummary s;
  s.name = d.name;
  s.format = d.format;
  s.source = d.sourcePath;
  s.startTime = d.startTime();
  s.endTime = d.endTime();
  addStream(s.streams, "scans", d.scans);
  addStream(s.streams, "wheel_ticks", d.wheelTicks);
  addStream(s.streams, "imu", d.imu);
  addStream(s.streams, "fog", d.fog);
  addStream(s.streams, "odometry", d.odometry);
  addStream(s.streams, "joints", d.joints);
  addStream(s.streams, "rgbd", d.rgbd);
  addStream(s.streams, "stereo", d.stereo);
  if (!d.scans.empty()) s.lidar = summarizeLidar(d.scans);
  s.calibration = calibration(d.robot);
  s.metadata = d.metadata;
  if (d.groundTruth) s.metadata["ground_truth_poses"] = std::to_string(d.groundTruth->poses.size());
  return s;
}

std::string summaryText(const DatasetSummary& s) {
  std::ostringstream o;
  o << "dataset  " << s.name << "\nformat   " << s.format << "\nsource   " << s.source << '\n'
    << fmt("span     %.3f s (%.6f to %.6f)\n", s.endTime - s.startTime, s.startTime, s.endTime)
    << "streams\n";
  for (const StreamSummary& st : s.streams) {
    char line[200];
    std::snprintf(line, sizeof line, "  %-12s %8zu  %8.2f Hz  %10.3f s\n", st.name.c_str(),
                  st.count, st.rateHz, st.endTime - st.startTime);
    o << line;
  }
  if (s.lidar) {
    const LidarSummary& l = *s.lidar;
    o << "lidar    " << l.beams << " beams, "
      << fmt("FOV %.2f deg from %.2f deg, range %.3f-%.2f m, ", l.fovDeg, l.angleMinDeg, l.rangeMin,
             l.rangeMax)
      << fmt("%.1f%% valid beams\n", 100.0 * l.validFraction);
  }
  o << "calibration\n";
  for (const auto& [k, v] : s.calibration) o << "  " << k << ": " << v << '\n';
  if (!s.metadata.empty()) o << "metadata\n";
  for (const auto& [k, v] : s.metadata) o << "  " << k << " = " << v << '\n';
  return o.str();
}

nlohmann::json summaryJson(const DatasetSummary& s) {
  nlohmann::json j;
  j["name"] = s.name;
  j["format"] = s.format;
  j["source"] = s.source;
  j["start_time"] = s.startTime;
  j["end_time"] = s.endTime;
  j["streams"] = nlohmann::json::array();
  for (const StreamSummary& st : s.streams) {
    j["streams"].push_back({{"name", st.name},
                            {"count", st.count},
                            {"rate_hz", st.rateHz},
                            {"start_time", st.startTime},
                            {"end_time", st.endTime}});
  }
  if (s.lidar) {
    const LidarSummary& l = *s.lidar;
    j["lidar"] = {
        {"beams", l.beams},        {"fov_deg", l.fovDeg},     {"angle_min_deg", l.angleMinDeg},
        {"range_min", l.rangeMin}, {"range_max", l.rangeMax}, {"valid_fraction", l.validFraction}};
  }
  j["calibration"] = nlohmann::json::object();
  for (const auto& [k, v] : s.calibration) j["calibration"][k] = v;
  j["metadata"] = s.metadata;
  return j;
}

}  // namespace pfslam
