#include "sim/odometry_model.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "geometry/angle.h"
#include "sim/sim_random.h"

namespace pfslam::sim {
namespace {

double slipAt(const std::vector<TurnSlip>& slips, double t) {
  for (const TurnSlip& s : slips) {
    if (t >= s.t0 && t <= s.t1) return s.slip;
  }
  return 0.0;
}

}  // namespace

std::vector<TimedPose> simulateOdometry(const SimPath& path, const OdometryErrors& e,
                                        const std::vector<TurnSlip>& slips, std::uint64_t seed) {
  if (!(e.rate > 0.0)) throw ConfigError("sim odometry rate: expected > 0 Hz");
  SimRandom rng = makeStream(seed, SimStream::Wheels, 0x0D0);
  const auto n = static_cast<std::size_t>(std::floor(path.duration() * e.rate)) + 1;
  std::vector<TimedPose> out;
  out.reserve(n);
  Pose2 odom = path.pose(0.0);
  PathState prev = path.at(0.0);
  out.push_back({0.0, odom});
  for (std::size_t k = 1; k < n; ++k) {
    const double t = static_cast<double>(k) / e.rate;
    const PathState cur = path.at(t);
    // True increment in the body frame of the previous pose.
    const double dTheta = cur.heading - prev.heading;
    const double wx = cur.x - prev.x, wy = cur.y - prev.y;
    const double dx = std::cos(prev.heading) * wx + std::sin(prev.heading) * wy;
    const double dy = -std::sin(prev.heading) * wx + std::cos(prev.heading) * wy;
    const double travel = std::hypot(wx, wy);
    const double scale = 1.0 + e.translationScale + rng.normal(e.translationNoise);
    const double turnNoise = rng.normal(e.turnNoise) * std::sqrt(std::abs(dTheta));
    const double driveNoise = rng.normal(e.headingNoise) * std::sqrt(travel);
    const double mTheta = dTheta * (1.0 + e.headingScale + slipAt(slips, t)) +
                          e.curvatureBias * travel + turnNoise + driveNoise;
    odom = odom * Pose2{dx * scale, dy * scale, mTheta};
    odom.theta = wrapAngle(odom.theta);
    out.push_back({t, odom});
    prev = cur;
  }
  return out;
}

Pose2 odometryAt(const std::vector<TimedPose>& odometry, double t) {
  if (odometry.empty()) throw Error("sim odometry: no samples");
  if (t <= odometry.front().t) return odometry.front().pose;
  if (t >= odometry.back().t) return odometry.back().pose;
  const double rate =
      static_cast<double>(odometry.size() - 1) / (odometry.back().t - odometry.front().t);
  const auto i =
      std::min(odometry.size() - 2, static_cast<std::size_t>((t - odometry.front().t) * rate));
  const TimedPose& a = odometry[i];
  const TimedPose& b = odometry[i + 1];
  const double u = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
  const double dTheta = wrapAngle(b.pose.theta - a.pose.theta);
  return {a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
          wrapAngle(a.pose.theta + u * dTheta)};
}

}  // namespace pfslam::sim
