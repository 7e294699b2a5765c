#include "sim/turning_path.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"

namespace pfslam::sim {
namespace {

// Appends states to a path under construction, one integration step at a time.
class PathBuilder {
 public:
  PathBuilder(double step, double x, double y, double heading) : step_(step) {
    PathState s;
    s.x = x;
    s.y = y;
    s.heading = heading;
    states_.push_back(s);
  }

  void rest(double seconds) {
    const auto n = static_cast<long>(std::lround(seconds / step_));
    for (long k = 0; k < n; ++k) push(0.0, 0.0, step_);
  }

  // Straight ahead by `length` metres: trapezoidal speed, from rest to rest.
  void straight(double length, double vMax, double accel) {
    double s = 0.0, v = 0.0;
    while (length - s > 1e-9) {
      const double brake = std::sqrt(2.0 * accel * (length - s));
      v = std::max(0.02, std::min({v + accel * step_, vMax, brake}));
      const double ds = std::min(v * step_, length - s);
      push(ds / step_, 0.0, step_);
      s += ds;
    }
    push(0.0, 0.0, step_);
  }

  // In place by `angle` radians: trapezoidal yaw rate up to `peak`, from rest to rest.
  InPlaceTurn turn(double angle, double peak, double yawAccel) {
    InPlaceTurn t{now(), 0.0, angle, 0.0};
    const double sign = angle >= 0.0 ? 1.0 : -1.0, total = std::abs(angle);
    double a = 0.0, w = 0.0;
    while (total - a > 1e-12) {
      const double brake = std::sqrt(2.0 * yawAccel * (total - a));
      w = std::max(0.05, std::min({w + yawAccel * step_, peak, brake}));
      const double da = std::min(w * step_, total - a);
      push(0.0, sign * da / step_, step_);
      t.peakRate = std::max(t.peakRate, da / step_);
      a += da;
    }
    push(0.0, 0.0, step_);
    t.t1 = now();
    return t;
  }

  double now() const { return states_.back().t; }
  double heading() const { return states_.back().heading; }
  std::vector<PathState> take() { return std::move(states_); }

 private:
  void push(double v, double omega, double dt) {
    PathState y = states_.back();
    const double mid = y.heading + 0.5 * omega * dt;
    y.t += dt;
    y.x += v * dt * std::cos(mid);
    y.y += v * dt * std::sin(mid);
    y.heading += omega * dt;
    y.distance += v * dt;
    y.v = v;
    y.omega = omega;
    states_.push_back(y);
  }

  double step_;
  std::vector<PathState> states_;
};

double legHeading(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(b.y() - a.y(), b.x() - a.x());
}

}  // namespace

TurningPath driveWithInPlaceTurns(const std::vector<Eigen::Vector2d>& route,
                                  const TurningPathOptions& o, SimRandom& rng) {
  if (route.size() < 3 || (route.front() - route.back()).norm() > 1e-9) {
    throw ConfigError("sim turning path: expected a closed route of at least 3 points");
  }
  if (!(o.minTurnRate > 0.0 && o.maxTurnRate >= o.minTurnRate && o.yawAccel > 0.0)) {
    throw ConfigError("sim turning path: expected 0 < minTurnRate <= maxTurnRate, yawAccel > 0");
  }
  PathBuilder b(o.step, route[0].x(), route[0].y(), legHeading(route[0], route[1]));
  TurningPath out;
  auto turn = [&](double angle) {
    b.rest(o.pause);
    out.turns.push_back(b.turn(angle, rng.uniform(o.minTurnRate, o.maxTurnRate), o.yawAccel));
    b.rest(o.pause);
  };
  b.rest(o.standStill);
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    const double length = (route[i + 1] - route[i]).norm();
    if (length < 0.5) throw ConfigError("sim turning path: a route leg is shorter than 0.5 m");
    if (rng.chance(o.spinChance)) {
      b.straight(0.5 * length, o.speed, o.accel);
      const double dir = rng.chance(0.5) ? 1.0 : -1.0;
      if (rng.chance(0.5)) {
        turn(dir * 2.0 * std::numbers::pi);  // full spin
      } else {
        turn(dir * std::numbers::pi);  // look back, then turn to the front again
        turn(-dir * std::numbers::pi);
      }
      b.straight(0.5 * length, o.speed, o.accel);
    } else {
      b.straight(length, o.speed, o.accel);
    }
    if (i + 2 < route.size()) {
      const double in = legHeading(route[i], route[i + 1]);
      const double next = legHeading(route[i + 1], route[i + 2]);
      turn(std::remainder(next - in, 2.0 * std::numbers::pi));
    }
  }
  b.rest(o.standStill);
  out.path = SimPath::fromStates(b.take(), o.step);
  return out;
}

}  // namespace pfslam::sim
