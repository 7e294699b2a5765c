#include "sim/sim_path.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "geometry/angle.h"

namespace pfslam::sim {
namespace {

constexpr double kSpacing = 0.01;  // metres between reference samples

// Reference samples: position and curvature (1/m), kSpacing apart.
struct Reference {
  std::vector<Eigen::Vector2d> p;
  std::vector<double> curvature;
  double length() const { return kSpacing * static_cast<double>(p.size() - 1); }
};

void appendLine(Reference& ref, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::lround(len / kSpacing)));
  for (int k = 1; k <= n; ++k) {
    ref.p.push_back(a + (b - a) * (static_cast<double>(k) / n));
    ref.curvature.push_back(0.0);
  }
}

// Arc from the tangent point of the incoming leg round `corner` (turn angle phi,
// signed, radius r) to the tangent point of the outgoing leg.
void appendArc(Reference& ref, const Eigen::Vector2d& from, const Eigen::Vector2d& dirIn,
               double phi, double r) {
  const Eigen::Vector2d normal = (phi > 0 ? 1.0 : -1.0) * Eigen::Vector2d(-dirIn.y(), dirIn.x());
  const Eigen::Vector2d centre = from + r * normal;
  const int n = std::max(1, static_cast<int>(std::lround(std::abs(phi) * r / kSpacing)));
  const Eigen::Vector2d arm0 = from - centre;
  for (int k = 1; k <= n; ++k) {
    const double a = phi * static_cast<double>(k) / n;
    const Eigen::Vector2d arm{std::cos(a) * arm0.x() - std::sin(a) * arm0.y(),
                              std::sin(a) * arm0.x() + std::cos(a) * arm0.y()};
    ref.p.push_back(centre + arm);
    ref.curvature.push_back((phi > 0 ? 1.0 : -1.0) / r);
  }
}

// Straight legs between the route's corners, corners rounded with radius r.
Reference buildReference(const std::vector<Eigen::Vector2d>& route, double r, int laps) {
  if (route.size() < 3 || (route.front() - route.back()).norm() > 1e-9) {
    throw ConfigError("sim route: expected a closed route of at least 3 points (first == last)");
  }
  std::vector<Eigen::Vector2d> pts;
  for (int lap = 0; lap < laps; ++lap) {
    pts.insert(pts.end(), route.begin() + (lap == 0 ? 0 : 1), route.end());
  }
  Reference ref;
  ref.p.push_back(pts.front());
  ref.curvature.push_back(0.0);
  Eigen::Vector2d cursor = pts.front();
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const Eigen::Vector2d in = (pts[i] - pts[i - 1]).normalized();
    const Eigen::Vector2d out = (pts[i + 1] - pts[i]).normalized();
    const double phi = std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out));
    const double cut = r * std::tan(0.5 * std::abs(phi));
    const Eigen::Vector2d t0 = pts[i] - cut * in;
    appendLine(ref, cursor, t0);
    if (std::abs(phi) > 1e-6) appendArc(ref, t0, in, phi, r);
    cursor = pts[i] + cut * out;
  }
  appendLine(ref, cursor, pts.back());
  return ref;
}

class PurePursuit {
 public:
  PurePursuit(const Reference& ref, const PathOptions& o) : ref_(ref), o_(o) {}

  // Advances `s` along the reference and returns the commanded (v, omega).
  Eigen::Vector2d command(const PathState& x, bool stopAtEnd) {
    const std::size_t n = ref_.p.size();
    // Nearest reference sample, searched forward from the last one (the figure-eight
    // crosses itself, so a global search could jump between laps).
    const std::size_t window = std::min(n - 1, nearest_ + 100);
    double best = 1e300;
    for (std::size_t k = nearest_; k <= window; ++k) {
      const double d = (ref_.p[k] - Eigen::Vector2d(x.x, x.y)).squaredNorm();
      if (d < best) best = d, nearest_ = k;
    }
    const auto ahead = static_cast<std::size_t>(o_.lookahead / kSpacing);
    const std::size_t target = std::min(n - 1, nearest_ + ahead);
    const Eigen::Vector2d d = ref_.p[target] - Eigen::Vector2d(x.x, x.y);
    const double alpha = wrapAngle(std::atan2(d.y(), d.x()) - x.heading);
    const double l = std::max(d.norm(), 1e-3);
    const double kappa = 2.0 * std::sin(alpha) / l;
    // Speed: cruise, slower where the reference turns within the next metre, and a
    // braking profile towards the end.
    double kMax = 0.0;
    for (std::size_t k = nearest_; k < std::min(n, nearest_ + 100); ++k) {
      kMax = std::max(kMax, std::abs(ref_.curvature[k]));
    }
    double v = o_.cruiseSpeed;
    if (kMax > 0.0) v = std::min(v, std::sqrt(o_.maxLateralAccel / kMax));
    if (stopAtEnd) {
      const double remaining = kSpacing * static_cast<double>(n - 1 - nearest_);
      v = std::min(v, std::sqrt(2.0 * 0.8 * o_.maxAccel * remaining));
    }
    return {v, v * kappa};
  }
  bool atEnd() const { return nearest_ + 1 >= ref_.p.size(); }

 private:
  const Reference& ref_;
  const PathOptions& o_;
  std::size_t nearest_ = 0;
};

PathState integrate(const PathState& x, double v, double omega, double dt) {
  PathState y = x;
  const double mid = x.heading + 0.5 * omega * dt;
  y.t = x.t + dt;
  y.x += v * dt * std::cos(mid);
  y.y += v * dt * std::sin(mid);
  y.heading += omega * dt;
  y.distance += v * dt;
  y.v = v;
  y.omega = omega;
  return y;
}

double approach(double current, double target, double maxStep) {
  return current + std::clamp(target - current, -maxStep, maxStep);
}

}  // namespace

SimPath SimPath::drive(const std::vector<Eigen::Vector2d>& route, const PathOptions& o) {
  if (!(o.step > 0.0) || !(o.cruiseSpeed > 0.0)) {
    throw ConfigError("sim path: expected step > 0 s and cruiseSpeed > 0 m/s");
  }
  if (!(o.duration <= kMaxDuration)) {
    throw ConfigError("sim path duration " + std::to_string(o.duration) + " s: expected at most " +
                      std::to_string(kMaxDuration) + " s");
  }
  const Reference once = buildReference(route, o.cornerRadius, 1);
  const bool stopAtEnd = o.duration <= 0.0;
  const int laps = stopAtEnd ? 1 : 1 + static_cast<int>(o.duration * o.cruiseSpeed / once.length());
  const Reference ref = laps == 1 ? once : buildReference(route, o.cornerRadius, laps);
  const Eigen::Vector2d dir0 = (ref.p[10] - ref.p[0]).normalized();
  SimPath path;
  path.step_ = o.step;
  path.referenceLength_ = once.length();
  PathState x;
  x.x = ref.p[0].x();
  x.y = ref.p[0].y();
  x.heading = std::atan2(dir0.y(), dir0.x());
  path.states_.push_back(x);
  const auto standSteps = static_cast<long>(std::lround(o.standStill / o.step));
  for (long k = 0; k < standSteps; ++k)
    path.states_.push_back(integrate(path.states_.back(), 0, 0, o.step));
  PurePursuit pursuit(ref, o);
  const double endTime = stopAtEnd ? 1e9 : o.duration;
  const double maxTime = o.standStill + 4.0 * ref.length() / o.cruiseSpeed + 60.0;
  while (true) {
    const PathState& cur = path.states_.back();
    const Eigen::Vector2d cmd = pursuit.command(cur, stopAtEnd);
    const double v = approach(cur.v, cmd.x(), o.maxAccel * o.step);
    const double w = approach(cur.omega, cmd.y(), o.maxYawAccel * o.step);
    path.states_.push_back(integrate(cur, v, w, o.step));
    const PathState& now = path.states_.back();
    if (now.t >= endTime - 1e-12) return path;
    if (stopAtEnd && pursuit.atEnd() && now.v == 0.0) break;
    if (now.t > maxTime) throw Error("sim path: the robot did not reach the end of its route");
  }
  for (long k = 0; k < standSteps; ++k)
    path.states_.push_back(integrate(path.states_.back(), 0, 0, o.step));
  return path;
}

SimPath SimPath::fromStates(std::vector<PathState> states, double step) {
  if (states.size() < 2 || !(step > 0.0)) {
    throw ConfigError("sim path: expected at least 2 states and a step > 0 s");
  }
  SimPath path;
  path.states_ = std::move(states);
  path.step_ = step;
  path.referenceLength_ = path.states_.back().distance;
  return path;
}

PathState SimPath::at(double t) const {
  if (t <= 0.0) return states_.front();
  const double u = t / step_;
  const auto i = static_cast<std::size_t>(u);
  if (i + 1 >= states_.size()) return states_.back();
  const double s = u - static_cast<double>(i);
  const PathState& a = states_[i];
  const PathState& b = states_[i + 1];
  PathState r;
  r.t = t;
  r.x = a.x + s * (b.x - a.x);
  r.y = a.y + s * (b.y - a.y);
  r.heading = a.heading + s * (b.heading - a.heading);
  r.v = b.v;
  r.omega = b.omega;
  r.distance = a.distance + s * (b.distance - a.distance);
  return r;
}

Pose2 SimPath::pose(double t) const {
  const PathState s = at(t);
  return {s.x, s.y, wrapAngle(s.heading)};
}

}  // namespace pfslam::sim
