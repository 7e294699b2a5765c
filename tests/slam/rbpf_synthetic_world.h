#pragma once
// Synthetic 2D worlds for the rbpf tests: walls as line segments, a ray caster giving the
// endpoints of a planar LiDAR (body frame = sensor frame, metres) at a known pose.
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose2.h"
#include "mapping/tiled_grid.h"

namespace pfslam::test {

struct Segment {
  Eigen::Vector2d a, b;
};

// World coordinates below are moved by kCellCentre (half a 5 cm cell) so that the walls
// run through cell centres: a wall on a cell boundary would be mapped half a cell to one
// side (its endpoints all round into the cells above it), a bias of the map, not of the
// matcher, that cancels in relative poses but would blur these tests.
inline constexpr double kCellCentre = 0.025;

inline std::vector<Segment> shifted(std::vector<Segment> world) {
  for (Segment& s : world) {
    s.a += Eigen::Vector2d::Constant(kCellCentre);
    s.b += Eigen::Vector2d::Constant(kCellCentre);
  }
  return world;
}

// A corridor along x: walls at y = ±halfWidth from x = −length/2 to +length/2.
inline std::vector<Segment> corridor(double length = 40.0, double halfWidth = 1.0) {
  return shifted({{{-length / 2, -halfWidth}, {length / 2, -halfWidth}},
                  {{-length / 2, halfWidth}, {length / 2, halfWidth}}});
}

// A room of w × h metres centred on the origin, with a pillar and an alcove so that no
// direction is unconstrained.
inline std::vector<Segment> room(double w = 8.0, double h = 6.0) {
  const double x = w / 2, y = h / 2;
  return shifted({{{-x, -y}, {x, -y}},
                  {{x, -y}, {x, 1.0}},
                  {{x, 1.0}, {x + 1.0, 1.0}},
                  {{x + 1.0, 1.0}, {x + 1.0, y}},
                  {{x + 1.0, y}, {-x, y}},
                  {{-x, y}, {-x, -y}},
                  {{1.0, -1.0}, {1.6, -1.0}},
                  {{1.6, -1.0}, {1.6, -0.4}},
                  {{1.6, -0.4}, {1.0, -0.4}},
                  {{1.0, -0.4}, {1.0, -1.0}}});
}

// Endpoints (sensor frame) of `beams` beams over `fov` radians centred ahead, seen from
// `pose`; beams without a hit within maxRange are dropped.
inline std::vector<Eigen::Vector2f> castScan(const std::vector<Segment>& world, const Pose2& pose,
                                             int beams = 361, double fov = 2 * std::numbers::pi,
                                             double maxRange = 20.0) {
  std::vector<Eigen::Vector2f> out;
  const Eigen::Vector2d o(pose.x, pose.y);
  for (int i = 0; i < beams; ++i) {
    const double a = -fov / 2 + fov * i / beams;
    const Eigen::Vector2d d(std::cos(pose.theta + a), std::sin(pose.theta + a));
    double best = std::numeric_limits<double>::infinity();
    for (const Segment& s : world) {
      const Eigen::Vector2d e = s.b - s.a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const Eigen::Vector2d w = s.a - o;
      const double t = (w.x() * e.y() - w.y() * e.x()) / den;
      const double u = (w.x() * d.y() - w.y() * d.x()) / den;
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    if (best < maxRange) out.emplace_back(best * std::cos(a), best * std::sin(a));
  }
  return out;
}

// A map of `world` built from scans at `poses` (true poses).
inline TiledGrid mapOf(const std::vector<Segment>& world, const std::vector<Pose2>& poses,
                       const TiledGridParams& params = {}) {
  TiledGrid grid(params);
  for (const Pose2& p : poses) {
    grid.integrate(Eigen::Vector2f::Zero(), castScan(world, p), {}, p, 30.0);
  }
  return grid;
}

// Appends the outline of the axis-aligned box with corners lo (south-west) and hi
// (north-east), anticlockwise from lo.
inline void addBox(std::vector<Segment>& w, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  w.push_back({lo, {hi.x(), lo.y()}});
  w.push_back({{hi.x(), lo.y()}, hi});
  w.push_back({hi, {lo.x(), hi.y()}});
  w.push_back({{lo.x(), hi.y()}, lo});
}

// A 20 m corridor (walls at y = ±1.2, ends at x = ±10) with pillars at irregular places,
// so that no direction is unconstrained.
inline std::vector<Segment> pillaredCorridor() {
  std::vector<Segment> w = {{{-10, -1.2}, {10, -1.2}},
                            {{10, -1.2}, {10, 1.2}},
                            {{10, 1.2}, {-10, 1.2}},
                            {{-10, 1.2}, {-10, -1.2}}};
  for (const auto& [x, y] : {std::pair{-7.0, 0.4},
                             {-4.6, -0.5},
                             {-2.1, 0.55},
                             {1.7, -0.45},
                             {3.4, 0.5},
                             {5.9, -0.3},
                             {7.6, 0.45}}) {
    const double h = 0.15;
    addBox(w, {x - h, y - h}, {x + h, y + h});
  }
  return shifted(w);
}

// A corridor along x (walls at y = ±1.2 from x = −20 to 20) with a post (0.2 m square) on
// each wall at every whole metre: any shift along it by a whole number of metres looks the
// same. `blockX` places a wall across its southern part (x = blockX, y from −1.2 to 0.5),
// the one thing that tells the periods apart.
inline std::vector<Segment> periodicCorridor(double blockX) {
  std::vector<Segment> w = {
      {{-20, -1.2}, {20, -1.2}}, {{-20, 1.2}, {20, 1.2}}, {{blockX, -1.2}, {blockX, 0.5}}};
  for (int x = -19; x <= 19; ++x) {
    for (const double y : {-1.2, 1.0}) {  // the post's south side
      addBox(w, {x - 0.1, y}, {x + 0.1, y + 0.2});
    }
  }
  return shifted(w);
}

// A revisit after drift in pillaredCorridor(): the east part was mapped long ago from the
// true poses (stamp 0 m of odometry); the robot then went round a loop and mapped the west
// part from poses that had drifted by `drift` (world frame: a drifted pose is drift ⊕ the
// true one; stamp 100 m). It is now at `truth`, where the two meet, believing it is at
// `drifted`; its scan (9.5 m range, to the east end wall) sees more of the recent, drifted map than
// of the old one. Map stamped before `before` (m) is the old map. The old map is seen within 3.5 m,
// the recent one within 3 m; both stamp the tiles of endpoints within 2.5 m. `world` may
// replace the pillared corridor (the poses stay those above).
struct RevisitScene {
  TiledGrid map;
  Pose2 truth, drifted;
  std::vector<Eigen::Vector2f> scan;
  double before = 50.0;
};

inline RevisitScene revisitScene(const Pose2& drift, const TiledGridParams& params = {},
                                 const std::vector<Segment>& world = pillaredCorridor()) {
  RevisitScene s{TiledGrid(params), {1.5, 0.1, 0.05}, {}, {}};
  const auto add = [&](const Pose2& truePose, const Pose2& at, double range, double stamp) {
    s.map.setWriteStamp(stamp, 2.5);
    s.map.integrate(Eigen::Vector2f::Zero(),
                    castScan(world, truePose, 361, 2 * std::numbers::pi, range), {}, at, 30.0);
  };
  for (const Pose2& p : {Pose2{4.0, 0.0, 0.0}, Pose2{6.0, 0.1, 0.0}, Pose2{8.0, 0.0, 0.0}})
    add(p, p, 3.5, 0.0);
  for (const Pose2& p : {Pose2{-7.0, 0.0, 3.1}, Pose2{-5.0, 0.1, 3.0}, Pose2{-3.0, 0.0, 3.1},
                         Pose2{-1.0, -0.1, 0.0}, Pose2{0.5, 0.0, 0.0}})
    add(p, drift * p, 3.0, 100.0);
  s.drifted = drift * s.truth;
  s.scan = castScan(world, s.truth, 361, 2 * std::numbers::pi, 9.5);
  return s;
}

}  // namespace pfslam::test
