#include "io/carmen_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "common/error.h"
#include "geometry/angle.h"
#include "io/carmen_line_parser.h"
#include "io/compressed_file.h"
#include "io/load_options.h"
#include "io/text_tokens.h"

namespace pfslam {
namespace {

namespace fs = std::filesystem;

// "intel.clf.bz2" → "intel".
std::string datasetName(const fs::path& p) {
  std::string stem = p.filename().string();
  for (const char* ext : {".bz2", ".gz", ".clf", ".log"}) {
    const std::string e(ext);
    if (stem.size() > e.size() && stem.ends_with(e)) stem.resize(stem.size() - e.size());
  }
  return stem;
}

bool hasCarmenExtension(const std::string& path) {
  const std::string n = fs::path(path).filename().string();
  for (const char* ext : {".clf", ".log", ".clf.gz", ".clf.bz2", ".log.gz", ".log.bz2"}) {
    if (n.ends_with(ext)) return true;
  }
  return false;
}

// Laser geometry decided after PARAM lines and options are known.
struct LaserDefaults {
  double fov = degToRad(CarmenLoader::kDefaultFovDeg);
  double maxRange = CarmenLoader::kDefaultMaxRange;
  bool maxRangeOverridden = false;
};

bool isLaserMaxRangeParam(const std::string& name) {
  return name.find("laser") != std::string::npos &&
         (name.ends_with("max_range") || name.ends_with("maxrange") || name.ends_with("laser_max"));
}

Scan makeScan(const CarmenLaser& l, const LaserDefaults& defaults) {
  Scan s;
  s.t = l.t;
  const std::size_t n = l.ranges.size();
  if (l.robotLaser) {
    s.angleMin = static_cast<float>(l.startAngle);
    s.angleIncrement = static_cast<float>(n > 1 ? l.fov / static_cast<double>(n - 1) : 0.0);
    s.rangeMax = static_cast<float>(defaults.maxRangeOverridden ? defaults.maxRange : l.maxRange);
  } else {
    // README convention: n even → fov/n (180 → 1°), n odd → fov/(n−1) (181, 361).
    const double steps = (n % 2 == 0) ? static_cast<double>(n) : static_cast<double>(n - 1);
    s.angleMin = static_cast<float>(-0.5 * defaults.fov);
    s.angleIncrement = static_cast<float>(steps > 0 ? defaults.fov / steps : 0.0);
    s.rangeMax = static_cast<float>(defaults.maxRange);
  }
  s.rangeMin = CarmenLoader::kMinRange;
  s.ranges = l.ranges;
  s.odometry = l.odomPose;
  return s;
}

// Records with their source line, for ordering checks and messages.
template <typename Record>
struct Lined {
  Record record;
  std::size_t line;
};

// Checks time order within a stream: small reversals are re-sorted, large ones rejected.
// Returns how many records have an earlier time stamp than their predecessor.
template <typename Record>
std::size_t sortByTime(std::vector<Lined<Record>>& records, const std::string& path,
                       const char* stream) {
  std::size_t reversals = 0;
  double latest = -std::numeric_limits<double>::infinity();
  double previous = latest;
  for (const auto& r : records) {
    const double t = r.record.t;
    reversals += t < previous ? 1 : 0;
    previous = t;
    if (t < latest) {
      if (latest - t > CarmenLoader::kMaxTimeReversal) {
        throw DataError(path + ":" + std::to_string(r.line) + ": " + stream +
                        " ipc_timestamp runs back by " + std::to_string(latest - t) +
                        " s; expected non-decreasing time stamps (tolerance " +
                        std::to_string(CarmenLoader::kMaxTimeReversal) + " s)");
      }
    }
    latest = std::max(latest, t);
  }
  if (reversals > 0) {
    std::stable_sort(records.begin(), records.end(),
                     [](const auto& a, const auto& b) { return a.record.t < b.record.t; });
  }
  return reversals;
}

struct ParsedLog {
  std::vector<Lined<CarmenLaser>> lasers;
  std::vector<Lined<CarmenOdom>> odom;
  std::vector<CarmenParam> params;
  std::size_t skipped = 0, robotLasers = 0;
};

ParsedLog parseLog(const std::string& text, const std::string& path, const ProgressFn& progress,
                   const std::stop_token& stop) {
  ParsedLog log;
  CarmenRecord rec;
  const std::size_t total = text.size();
  const char* base = text.data();
  forEachLine(text, [&](std::string_view line, std::size_t lineNo) {
    if ((lineNo & 1023) == 0 &&
        !reportProgress(progress, stop, static_cast<std::size_t>(line.data() - base), total)) {
      throw Cancelled();
    }
    CarmenLineKind kind;
    try {
      kind = parseCarmenLine(line, rec);
    } catch (const DataError& e) {
      throw DataError(path + ":" + std::to_string(lineNo) + ": " + e.what());
    }
    switch (kind) {
      case CarmenLineKind::Odom:
        log.odom.push_back({rec.odom, lineNo});
        break;
      case CarmenLineKind::Laser:
        log.robotLasers += rec.laser.robotLaser ? 1 : 0;
        log.lasers.push_back({rec.laser, lineNo});
        break;
      case CarmenLineKind::Param:
        log.params.push_back(rec.param);
        break;
      case CarmenLineKind::Skip:
        log.skipped += line.empty() ? 0 : 1;
        break;
    }
  });
  return log;
}

// Applies PARAM lines: laser max range, front laser offset (m, along body x).
LaserDefaults applyParams(const ParsedLog& log, const LoadOptions& o, RobotModel& robot) {
  LaserDefaults d;
  for (const CarmenParam& p : log.params) {
    double v = 0.0;
    if (!parseDouble(p.value, v) || !std::isfinite(v)) continue;
    if (isLaserMaxRangeParam(p.name) && v > 0.0) d.maxRange = v;
    if (p.name == "robot_frontlaser_offset") robot.lidarToBody.translation().x() = v;
  }
  if (o.flaserFovDeg) d.fov = degToRad(*o.flaserFovDeg);
  if (o.maxRange) {
    d.maxRange = *o.maxRange;
    d.maxRangeOverridden = true;
  }
  return d;
}

// ROBOTLASER1 carries the laser pose and the robot pose: their difference is the mount.
void mountFromRobotLaser(const ParsedLog& log, RobotModel& robot) {
  for (const auto& l : log.lasers) {
    if (!l.record.robotLaser) continue;
    const Pose2 mount = Pose2::between(l.record.odomPose, l.record.laserPose);
    robot.lidarToBody = Eigen::Isometry3d::Identity();
    robot.lidarToBody.translate(Eigen::Vector3d(mount.x, mount.y, 0.0));
    robot.lidarToBody.rotate(Eigen::AngleAxisd(mount.theta, Eigen::Vector3d::UnitZ()));
    return;
  }
}

}  // namespace

int CarmenLoader::canRead(const std::string& path) const {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return 0;
  int score = hasCarmenExtension(path) ? 10 : 0;
  const std::string head = peekDecompressed(path, 1 << 16);
  bool sawMessage = false;
  forEachLine(head, [&](std::string_view line, std::size_t) {
    TokenCursor t(line);
    const std::string_view name = t.next();
    if (name == "FLASER" || name == "ODOM" || name == "ROBOTLASER1" || name == "PARAM" ||
        name == "SYNC" || name == "TRUEPOS" || name == "RLASER") {
      sawMessage = true;
    }
  });
  return score + (sawMessage ? 60 : 0);
}

Dataset CarmenLoader::load(const std::string& path, const LoadOptions& options,
                           const ProgressFn& progress, std::stop_token stop) const {
  validateLoadOptions(options);
  const std::string text = readDecompressed(path);
  ParsedLog log = parseLog(text, path, progress, stop);
  if (log.lasers.empty() && log.odom.empty()) {
    throw DataError(path + ": no ODOM, FLASER or ROBOTLASER1 lines; expected a CARMEN log");
  }
  Dataset d;
  d.name = datasetName(path);
  d.format = name();
  d.sourcePath = path;
  d.robot.name = "carmen";
  d.robot.motionSource = MotionSource::Odometry;
  const LaserDefaults defaults = applyParams(log, options, d.robot);
  mountFromRobotLaser(log, d.robot);

  const std::size_t scanReversals = sortByTime(log.lasers, path, "laser");
  const std::size_t odomReversals = sortByTime(log.odom, path, "ODOM");
  d.scans.reserve(log.lasers.size());
  for (const auto& l : log.lasers) d.scans.push_back(makeScan(l.record, defaults));
  d.odometry.reserve(log.odom.size());
  for (const auto& o : log.odom) {
    d.odometry.push_back({o.record.t, o.record.pose, o.record.tv, o.record.rv});
  }
  d.metadata["carmen.laser_lines"] = std::to_string(log.lasers.size());
  d.metadata["carmen.robotlaser1_lines"] = std::to_string(log.robotLasers);
  d.metadata["carmen.odom_lines"] = std::to_string(log.odom.size());
  d.metadata["carmen.skipped_lines"] = std::to_string(log.skipped);
  d.metadata["carmen.reordered_scans"] = std::to_string(scanReversals);
  d.metadata["carmen.reordered_odom"] = std::to_string(odomReversals);
  applyLoadOptions(d, options);
  reportProgress(progress, stop, text.size(), text.size());
  return d;
}

}  // namespace pfslam
