#include "sim/laser_model.h"

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "common/parallel_for.h"
#include "geometry/angle.h"
#include "sim/sim_random.h"

namespace pfslam::sim {

// Must match CarmenLoader::kMinRange (the loader's "no measurement" bound).
constexpr float kCarmenMinRange = 1e-3F;

LaserConfig flaserConfig(int beams) {
  if (beams < 2) throw ConfigError("sim laser: expected at least 2 beams");
  LaserConfig c;
  c.beams = beams;
  c.robotLaser = false;
  const double steps = beams % 2 == 0 ? beams : beams - 1;
  c.startAngle = -0.5 * degToRad(180.0);
  c.fov = degToRad(180.0) * (beams - 1) / steps;
  return c;
}

LaserConfig robotLaserConfig(int beams, double startDeg, double fovDeg) {
  if (beams < 2) throw ConfigError("sim laser: expected at least 2 beams");
  LaserConfig c;
  c.beams = beams;
  c.robotLaser = true;
  c.startAngle = degToRad(startDeg);
  c.fov = degToRad(fovDeg);
  return c;
}

Scan scanGeometry(const LaserConfig& c) {
  Scan s;
  const auto n = static_cast<double>(c.beams);
  if (c.robotLaser) {
    s.angleMin = static_cast<float>(c.startAngle);
    s.angleIncrement = static_cast<float>(c.fov / (n - 1.0));
  } else {
    // As CarmenLoader::makeScan for FLASER with its default 180° field of view.
    const double fov = degToRad(180.0);
    const double steps = c.beams % 2 == 0 ? n : n - 1.0;
    s.angleMin = static_cast<float>(-0.5 * fov);
    s.angleIncrement = static_cast<float>(fov / steps);
  }
  s.rangeMin = kCarmenMinRange;
  s.rangeMax = static_cast<float>(c.rangeMax);
  return s;
}

std::vector<Scan> simulateLaser(const SimWorld& world, const SimPath& path, const LaserConfig& c,
                                const std::vector<double>& times, double startTime,
                                std::uint64_t seed) {
  const Scan geometry = scanGeometry(c);
  const double perMetre = std::round(1.0 / c.resolution);
  std::vector<Scan> scans(times.size(), geometry);
  parallelFor(0, times.size(), 1, [&](std::size_t k) {
    SimRandom rng = makeStream(seed, SimStream::Lidar, 0x5C0000 + k);
    Scan& s = scans[k];
    s.t = times[k];
    const Pose2 laser = path.pose(times[k] - startTime) * c.mount;
    const Eigen::Vector2d origin{laser.x, laser.y};
    s.ranges.resize(static_cast<std::size_t>(c.beams));
    for (std::size_t i = 0; i < s.ranges.size(); ++i) {
      const double a = laser.theta + static_cast<double>(s.angle(i));
      const RayHit hit = world.castRay(origin, {std::cos(a), std::sin(a)}, c.rangeMax);
      const double noise = rng.normal(c.rangeNoise);
      const bool dropped = rng.chance(c.dropoutRate);
      const bool noEcho = rng.chance(c.noReturnRate);
      // k / q (q = 1 / resolution, an integer) is the double nearest the decimal k / q,
      // so the float written as text and parsed back is this same float.
      const double r = std::round((hit.range + noise) * perMetre) / perMetre;
      if (dropped) {
        s.ranges[i] = 0.0F;
      } else if (noEcho || !hit.hit || !(r < c.rangeMax)) {
        s.ranges[i] = c.noReturn;
      } else {
        s.ranges[i] = static_cast<float>(std::max(r, c.resolution));
      }
    }
  });
  return scans;
}

}  // namespace pfslam::sim
