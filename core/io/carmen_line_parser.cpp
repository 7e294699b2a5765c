#include "io/carmen_line_parser.h"

#include <cmath>

#include "common/error.h"
#include "io/text_tokens.h"

namespace pfslam {
namespace {

// Largest beam count accepted (a guard against corrupt counts allocating gigabytes).
constexpr long kMaxBeams = 100000;

class FieldReader {
 public:
  FieldReader(std::string_view line, std::string_view message) : tokens_(line), message_(message) {
    tokens_.next();  // the message name
  }

  double number(const char* field) {
    const std::string_view tok = tokens_.next();
    ++index_;
    double v = 0.0;
    if (tok.empty()) fail(std::string("missing field '") + field + "'");
    if (!parseDouble(tok, v)) {
      fail(std::string("field '") + field + "' is not a number: '" +
           std::string(tok.substr(0, 40)) + "'");
    }
    return v;
  }
  double finite(const char* field) {
    const double v = number(field);
    if (!std::isfinite(v)) fail(std::string("field '") + field + "' must be finite");
    return v;
  }
  long count(const char* field) {
    const double v = finite(field);
    if (v < 0 || v > kMaxBeams || v != std::floor(v)) {
      fail(std::string("field '") + field + "' must be an integer in [0, " +
           std::to_string(kMaxBeams) + "]");
    }
    return static_cast<long>(v);
  }
  std::string_view token(const char* field) {
    const std::string_view tok = tokens_.next();
    ++index_;
    if (tok.empty()) fail(std::string("missing field '") + field + "'");
    return tok;
  }
  Pose2 pose(const char* x, const char* y, const char* theta) {
    Pose2 p;
    p.x = finite(x);
    p.y = finite(y);
    p.theta = finite(theta);
    return p;
  }
  // Ranges: NaN kept (invalid beam), +inf kept (no return), negative / -inf rejected.
  void ranges(long n, std::vector<float>& out) {
    out.resize(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i) {
      const double r = number("range");
      if (r < 0.0) fail("range of beam " + std::to_string(i) + " is negative");
      out[static_cast<std::size_t>(i)] = static_cast<float>(r);
    }
  }
  void skip(long n, const char* field) {
    for (long i = 0; i < n; ++i) number(field);
  }
  // The common tail: ipc_timestamp hostname logger_timestamp; returns ipc_timestamp.
  double timestamp() {
    const double t = finite("ipc_timestamp");
    token("hostname");
    finite("logger_timestamp");
    return t;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw DataError(std::string(message_) + " field " + std::to_string(index_) + ": " + what);
  }

 private:
  TokenCursor tokens_;
  std::string_view message_;
  int index_ = 0;
};

void parseOdom(std::string_view line, CarmenOdom& o) {
  FieldReader f(line, "ODOM");
  o.pose = f.pose("x", "y", "theta");
  o.tv = f.finite("tv");
  o.rv = f.finite("rv");
  o.accel = f.finite("accel");
  o.t = f.timestamp();
}

void parseFlaser(std::string_view line, CarmenLaser& l) {
  FieldReader f(line, "FLASER");
  l.robotLaser = false;
  l.startAngle = l.fov = l.angularResolution = l.maxRange = CarmenLaser::kUnknown;
  const long n = f.count("num_readings");
  if (n == 0) f.fail("num_readings must be positive");
  f.ranges(n, l.ranges);
  l.laserPose = f.pose("x", "y", "theta");
  l.odomPose = f.pose("odom_x", "odom_y", "odom_theta");
  l.t = f.timestamp();
}

void parseRobotLaser(std::string_view line, CarmenLaser& l) {
  FieldReader f(line, "ROBOTLASER1");
  l.robotLaser = true;
  f.finite("laser_type");
  l.startAngle = f.finite("start_angle");
  l.fov = f.finite("fov");
  l.angularResolution = f.finite("angular_res");
  l.maxRange = f.finite("max_range");
  f.finite("accuracy");
  f.finite("remission_mode");
  const long n = f.count("num_readings");
  if (n == 0) f.fail("num_readings must be positive");
  f.ranges(n, l.ranges);
  f.skip(f.count("num_remissions"), "remission");
  l.laserPose = f.pose("laser_x", "laser_y", "laser_theta");
  l.odomPose = f.pose("robot_x", "robot_y", "robot_theta");
  f.skip(5, "tv/rv/forward_safety/side_safety/turn_axis");
  l.t = f.timestamp();
}

void parseParam(std::string_view line, CarmenParam& p) {
  FieldReader f(line, "PARAM");
  p.name = f.token("param_name");
  p.value = f.token("param_value");
}

}  // namespace

CarmenLineKind parseCarmenLine(std::string_view line, CarmenRecord& out) {
  TokenCursor tokens(line);
  const std::string_view name = tokens.next();
  if (name.empty() || name.front() == '#') return CarmenLineKind::Skip;
  if (name == "ODOM") {
    parseOdom(line, out.odom);
    return CarmenLineKind::Odom;
  }
  if (name == "FLASER") {
    parseFlaser(line, out.laser);
    return CarmenLineKind::Laser;
  }
  if (name == "ROBOTLASER1") {
    parseRobotLaser(line, out.laser);
    return CarmenLineKind::Laser;
  }
  if (name == "PARAM") {
    parseParam(line, out.param);
    return CarmenLineKind::Param;
  }
  return CarmenLineKind::Skip;
}

}  // namespace pfslam
