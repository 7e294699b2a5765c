#include "sim/sim_sensors.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/error.h"
#include "common/parallel_for.h"
#include "geometry/angle.h"
#include "sim/sim_random.h"
#include "sim/sim_robot.h"

namespace pfslam::sim {

std::vector<double> sensorTimes(double start, double end, double rate, double offset, double jitter,
                                std::uint64_t seed, std::uint64_t stream) {
  if (!(rate > 0.0)) throw ConfigError("sim sensor rate: expected > 0 Hz");
  if (jitter * rate >= 0.5) throw ConfigError("sim sensor jitter: expected < half a period");
  SimRandom rng = makeStream(seed, SimStream::Timing, stream);
  std::vector<double> times;
  const auto n = static_cast<std::size_t>(std::floor((end - start - offset) * rate)) + 1;
  times.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = start + offset + static_cast<double>(k) / rate + rng.uniform(-jitter, jitter);
    if (t >= start && t <= end) times.push_back(t);
  }
  return times;
}

std::vector<WheelTicks> simulateWheels(const SimPath& path, const std::vector<double>& times,
                                       double startTime, const SensorOptions& o,
                                       std::uint64_t seed) {
  SimRandom rng = makeStream(seed, SimStream::Wheels);
  // Wheels FR, FL, RR, RL: true rotation in ticks (fractional), counted as integers.
  const std::array<double, 4> scale{o.wheelScaleRight, o.wheelScaleLeft, o.wheelScaleRight,
                                    o.wheelScaleLeft};
  const std::array<double, 4> side{+1.0, -1.0, +1.0, -1.0};  // right wheels: +heading·b/2
  std::array<double, 4> rotation{};                          // cumulative ticks
  std::array<long, 4> counted{};                             // cumulative integer ticks reported
  std::vector<WheelTicks> out;
  out.reserve(times.size());
  PathState prev = path.at(0.0);
  for (double t : times) {
    const PathState cur = path.at(t - startTime);
    std::array<long, 4> counts{};
    for (std::size_t w = 0; w < 4; ++w) {
      const double travel = (cur.distance - prev.distance) +
                            side[w] * 0.5 * kTrackWidth * (cur.heading - prev.heading);
      const double slip = 1.0 + rng.normal(o.wheelSlip);
      rotation[w] += travel * slip / (kMetresPerTick * scale[w]);
      const auto now = static_cast<long>(std::floor(rotation[w]));
      counts[w] = now - counted[w];
      counted[w] = now;
    }
    out.push_back({t, 0.5 * static_cast<double>(counts[1] + counts[3]),
                   0.5 * static_cast<double>(counts[0] + counts[2])});
    prev = cur;
  }
  return out;
}

std::vector<ImuSample> simulateImu(const SimPath& path, const std::vector<double>& times,
                                   double startTime, const SensorOptions& o, std::uint64_t seed) {
  SimRandom gyro = makeStream(seed, SimStream::Gyro);
  SimRandom accel = makeStream(seed, SimStream::Accelerometer);
  const double bias = (gyro.chance(0.5) ? 1.0 : -1.0) * gyro.uniform(o.gyroBiasMin, o.gyroBiasMax);
  std::vector<ImuSample> out;
  out.reserve(times.size());
  constexpr double kDt = 0.01;  // seconds, finite difference for dv/dt
  for (double t : times) {
    const double tp = t - startTime;
    const PathState s = path.at(tp);
    const double dv = (path.at(tp + 0.5 * kDt).v - path.at(tp - 0.5 * kDt).v) / kDt;
    ImuSample m;
    m.t = t;
    m.angularVelocity = {gyro.normal(o.gyroNoise), gyro.normal(o.gyroNoise),
                         (1.0 + o.gyroScale) * s.omega + bias + gyro.normal(o.gyroNoise)};
    m.linearAcceleration = {dv + accel.normal(o.accelNoise),
                            s.v * s.omega + accel.normal(o.accelNoise),
                            9.80665 + accel.normal(o.accelNoise)};
    out.push_back(m);
  }
  return out;
}

std::vector<double> idealRanges(const SimWorld& world, const Pose2& lidarPose,
                                const SensorOptions& o) {
  std::vector<double> ranges(static_cast<std::size_t>(o.lidarBeams));
  const double fov = degToRad(o.lidarFovDeg);
  const double inc = fov / (o.lidarBeams - 1);
  const Eigen::Vector2d origin{lidarPose.x, lidarPose.y};
  for (int i = 0; i < o.lidarBeams; ++i) {
    const double a = lidarPose.theta - 0.5 * fov + inc * i;
    const RayHit hit = world.castRay(origin, {std::cos(a), std::sin(a)}, o.rangeMax);
    ranges[static_cast<std::size_t>(i)] =
        hit.hit ? hit.range : std::numeric_limits<double>::infinity();
  }
  return ranges;
}

std::vector<Scan> simulateScans(const SimWorld& world, const SimPath& path, const RobotModel& robot,
                                const std::vector<double>& times, double startTime,
                                const SensorOptions& o, std::uint64_t seed) {
  std::vector<Scan> scans(times.size());
  const Pose2 mount = robot.lidarPose2();
  const float fov = static_cast<float>(degToRad(o.lidarFovDeg));
  parallelFor(0, times.size(), 1, [&](std::size_t k) {
    SimRandom rng = makeStream(seed, SimStream::Lidar, k);
    Scan& s = scans[k];
    s.t = times[k];
    s.angleMin = -0.5F * fov;
    s.angleIncrement = fov / static_cast<float>(o.lidarBeams - 1);
    s.rangeMin = static_cast<float>(o.rangeMin);
    s.rangeMax = static_cast<float>(o.rangeMax);
    const std::vector<double> ideal =
        idealRanges(world, path.pose(times[k] - startTime) * mount, o);
    s.ranges.resize(ideal.size());
    for (std::size_t i = 0; i < ideal.size(); ++i) {
      const double noise = rng.normal(o.rangeNoise);
      const bool dropped = rng.chance(o.dropoutRate);
      const double r = ideal[i] + noise;
      s.ranges[i] = dropped || !(r >= o.rangeMin && r < o.rangeMax) ? 0.0F : static_cast<float>(r);
    }
  });
  return scans;
}

}  // namespace pfslam::sim
