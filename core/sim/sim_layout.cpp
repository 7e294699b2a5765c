#include "sim/sim_layout.h"

#include <algorithm>
#include <cmath>

#include "sim/sim_random.h"

namespace pfslam::sim {
namespace {

constexpr double kWall = 0.15;       // wall thickness, metres
constexpr double kWallHeight = 2.4;  // metres
constexpr double kDoor = 1.0;        // door width, metres

// Building-frame dimensions drawn from the seed (metres).
struct Plan {
  double w, h;            // building interior
  double c;               // corridor width
  double dB, dT, dL, dR;  // depth of the room strips outside the ring
  double xm;              // centre line of the cross corridor
  double ringX0() const { return dL; }
  double ringX1() const { return w - dR; }
  double ringY0() const { return dB; }
  double ringY1() const { return h - dT; }
  double coreX0() const { return dL + c; }
  double coreX1() const { return w - dR - c; }
  double coreY0() const { return dB + c; }
  double coreY1() const { return h - dT - c; }
};

class Builder {
 public:
  explicit Builder(std::uint64_t seed)
      : layoutRng_(makeStream(seed, SimStream::Layout)),
        floorRng_(makeStream(seed, SimStream::Floor)) {}

  Layout build();

 private:
  Plan drawPlan();
  void addWallX(double y, double x0, double x1, cv::Vec3b colour);  // wall along x at y
  void addWallY(double x, double y0, double y1, cv::Vec3b colour);  // wall along y at x
  void addDoorX(double y, double x0, double x1);  // door in a wall along x, within [x0, x1]
  void addDoorY(double x, double y0, double y1);
  void addRoom(const Box& room);
  void addFurniture(const Box& room);
  void addPillars(const Plan& p);
  void splitStripX(double y0, double y1, double x0, double x1, double doorY, double doorX0,
                   double doorX1);
  void splitStripY(double x0, double x1, double y0, double y1, double doorX, double doorY0,
                   double doorY1);
  FloorStyle roomStyle();
  cv::Vec3b pastel();

  SimRandom layoutRng_;
  SimRandom floorRng_;
  Layout out_;
  std::vector<Box> doorsFree_;  // keep-out zones in front of doors (no furniture)
};

Plan Builder::drawPlan() {
  Plan p{};
  p.w = layoutRng_.uniform(20.0, 25.0);
  p.h = layoutRng_.uniform(13.5, 16.0);
  p.c = layoutRng_.uniform(1.8, 2.2);
  p.dB = layoutRng_.uniform(3.0, 4.0);
  p.dT = layoutRng_.uniform(3.0, 4.0);
  p.dL = layoutRng_.uniform(2.6, 3.4);
  p.dR = layoutRng_.uniform(2.6, 3.4);
  const double mid = 0.5 * (p.coreX0() + p.coreX1());
  p.xm = mid + layoutRng_.uniform(-1.0, 1.0);
  return p;
}

cv::Vec3b Builder::pastel() {
  auto c = [&] { return static_cast<unsigned char>(floorRng_.uniformInt(150, 235)); };
  return {c(), c(), c()};
}

FloorStyle Builder::roomStyle() {
  FloorStyle s;
  s.pattern = static_cast<FloorPattern>(floorRng_.uniformInt(0, 4));
  auto channel = [&] { return static_cast<unsigned char>(floorRng_.uniformInt(40, 230)); };
  s.colourA = {channel(), channel(), channel()};
  // The second colour differs clearly from the first so that the pattern is visible.
  for (int k = 0; k < 3; ++k) {
    const int a = s.colourA[k];
    s.colourB[k] = static_cast<unsigned char>(a > 135 ? a - floorRng_.uniformInt(60, 100)
                                                      : a + floorRng_.uniformInt(60, 100));
  }
  s.period = floorRng_.uniform(0.3, 0.8);
  s.alongX = floorRng_.chance(0.5);
  return s;
}

void Builder::addWallX(double y, double x0, double x1, cv::Vec3b colour) {
  out_.solids.push_back(
      {{x0 - kWall / 2, y - kWall / 2, x1 + kWall / 2, y + kWall / 2}, colour, kWallHeight});
}

void Builder::addWallY(double x, double y0, double y1, cv::Vec3b colour) {
  out_.solids.push_back(
      {{x - kWall / 2, y0 - kWall / 2, x + kWall / 2, y1 + kWall / 2}, colour, kWallHeight});
}

void Builder::addDoorX(double y, double x0, double x1) {
  const double a = layoutRng_.uniform(x0, std::max(x0, x1 - kDoor));
  out_.openings.push_back({a, y - kWall, a + kDoor, y + kWall});
  doorsFree_.push_back({a - 0.4, y - 1.4, a + kDoor + 0.4, y + 1.4});
}

void Builder::addDoorY(double x, double y0, double y1) {
  const double a = layoutRng_.uniform(y0, std::max(y0, y1 - kDoor));
  out_.openings.push_back({x - kWall, a, x + kWall, a + kDoor});
  doorsFree_.push_back({x - 1.4, a - 0.4, x + 1.4, a + kDoor + 0.4});
}

void Builder::addFurniture(const Box& room) {
  const int n = layoutRng_.uniformInt(1, 3);
  for (int k = 0; k < n; ++k) {
    const double w = layoutRng_.uniform(0.4, 1.2), d = layoutRng_.uniform(0.4, 0.8);
    const bool rotate = layoutRng_.chance(0.5);
    const double bw = rotate ? d : w, bh = rotate ? w : d;
    const double m = 0.35;
    if (room.width() < bw + 2 * m || room.height() < bh + 2 * m) continue;
    const double x = layoutRng_.uniform(room.x0 + m, room.x1 - m - bw);
    const double y = layoutRng_.uniform(room.y0 + m, room.y1 - m - bh);
    const Box b{x, y, x + bw, y + bh};
    const bool blocksDoor = std::any_of(doorsFree_.begin(), doorsFree_.end(), [&](const Box& f) {
      return b.x0 < f.x1 && b.x1 > f.x0 && b.y0 < f.y1 && b.y1 > f.y0;
    });
    if (blocksDoor) continue;
    const auto wood = static_cast<unsigned char>(layoutRng_.uniformInt(40, 110));
    out_.solids.push_back(
        {b,
         {static_cast<unsigned char>(wood / 2), wood, static_cast<unsigned char>(wood + 60)},
         layoutRng_.uniform(0.7, 1.8)});
  }
}

void Builder::addRoom(const Box& room) {
  out_.floors.push_back({room, roomStyle(), false});
  ++out_.roomCount;
}

// Divides the strip [x0, x1] × [y0, y1] into rooms by walls along y; each room gets a
// door in the corridor wall at y = doorY, placed within [doorX0, doorX1].
void Builder::splitStripX(double y0, double y1, double x0, double x1, double doorY, double doorX0,
                          double doorX1) {
  double a = x0;
  const cv::Vec3b colour = pastel();
  while (a < x1 - 0.1) {
    double b = a + layoutRng_.uniform(3.5, 5.5);
    if (x1 - b < 2.5) b = x1;
    // The first and last rooms must reach far enough along the corridor for a door.
    if (a == x0 && b < doorX0 + kDoor + 0.4) b = std::min(x1, doorX0 + kDoor + 0.6);
    if (b < x1 && b > doorX1 - kDoor - 0.4) b = x1;
    const double da = std::max(a + 0.3, doorX0), db = std::min(b - 0.3, doorX1);
    if (db - da >= kDoor) addDoorX(doorY, da, db);
    addRoom({a, y0, b, y1});
    if (b < x1) addWallY(b, y0, y1, colour);
    a = b;
  }
}

void Builder::splitStripY(double x0, double x1, double y0, double y1, double doorX, double doorY0,
                          double doorY1) {
  double a = y0;
  const cv::Vec3b colour = pastel();
  while (a < y1 - 0.1) {
    double b = a + layoutRng_.uniform(3.0, 5.0);
    if (y1 - b < 2.5) b = y1;
    const double da = std::max(a + 0.3, doorY0), db = std::min(b - 0.3, doorY1);
    if (db - da >= kDoor) addDoorY(doorX, da, db);
    addRoom({x0, a, x1, b});
    if (b < y1) addWallX(b, x0, x1, colour);
    a = b;
  }
}

// Pillars stand against the corridor walls, clear of corners and junctions; they give
// a scan matcher features along otherwise self-similar corridors.
void Builder::addPillars(const Plan& p) {
  const cv::Vec3b grey{150, 150, 155};
  const double s = 0.3;
  auto place = [&](const Box& b) {
    const bool atDoor = std::any_of(out_.openings.begin(), out_.openings.end(), [&](const Box& o) {
      return b.x0 < o.x1 + 0.3 && b.x1 > o.x0 - 0.3 && b.y0 < o.y1 + 0.3 && b.y1 > o.y0 - 0.3;
    });
    if (!atDoor) out_.solids.push_back({b, grey, kWallHeight});
  };
  auto alongX = [&](double y, bool below, double x0, double x1) {
    for (double x = x0 + 1.8; x < x1 - 1.8; x += layoutRng_.uniform(3.0, 4.5)) {
      const double yy = below ? y + kWall / 2 : y - kWall / 2 - s;
      place({x, yy, x + s, yy + s});
    }
  };
  alongX(p.ringY0(), true, p.ringX0() + p.c, p.xm - p.c / 2);
  alongX(p.ringY1(), false, p.xm + p.c / 2, p.ringX1() - p.c);
  auto alongY = [&](double x, bool right, double y0, double y1) {
    for (double y = y0 + 1.8; y < y1 - 1.8; y += layoutRng_.uniform(3.0, 4.5)) {
      const double xx = right ? x + kWall / 2 : x - kWall / 2 - s;
      place({xx, y, xx + s, y + s});
    }
  };
  alongY(p.ringX0(), true, p.ringY0() + p.c, p.ringY1() - p.c);
  alongY(p.ringX1(), false, p.ringY0() + p.c, p.ringY1() - p.c);
}

// Building frame → world frame: the route's start goes to the origin and its initial
// heading (building −y) to world +x, a rotation by +90°.
Eigen::Vector2d toWorld(const Eigen::Vector2d& p, const Eigen::Vector2d& s) {
  return {-(p.y() - s.y()), p.x() - s.x()};
}

Box toWorld(const Box& b, const Eigen::Vector2d& s) {
  return {-(b.y1 - s.y()), b.x0 - s.x(), -(b.y0 - s.y()), b.x1 - s.x()};
}

Layout Builder::build() {
  const Plan p = drawPlan();
  const cv::Vec3b outer{180, 205, 225}, corridorWall{215, 215, 210};
  out_.corridorWidth = p.c;
  // Corridor floors: ring and cross corridor, light tiles.
  const FloorStyle corridorStyle{FloorPattern::Tiles, {205, 205, 200}, {150, 150, 145}, 0.6, true};
  out_.floors.push_back({{0, 0, p.w, p.h}, corridorStyle, true});
  // Outer walls.
  addWallX(0, 0, p.w, outer);
  addWallX(p.h, 0, p.w, outer);
  addWallY(0, 0, p.h, outer);
  addWallY(p.w, 0, p.h, outer);
  // Ring: outer boundary walls with the room strips behind them.
  addWallX(p.ringY0(), 0, p.w, corridorWall);
  addWallX(p.ringY1(), 0, p.w, corridorWall);
  addWallY(p.ringX0(), p.ringY0(), p.ringY1(), corridorWall);
  addWallY(p.ringX1(), p.ringY0(), p.ringY1(), corridorWall);
  const double ca = p.ringX0() + 0.2, cb = p.ringX1() - 0.2;  // door range on x strips
  splitStripX(0, p.ringY0(), 0, p.w, p.ringY0(), ca, cb);
  splitStripX(p.ringY1(), p.h, 0, p.w, p.ringY1(), ca, cb);
  splitStripY(0, p.ringX0(), p.ringY0(), p.ringY1(), p.ringX0(), p.ringY0() + 0.2,
              p.ringY1() - 0.2);
  splitStripY(p.ringX1(), p.w, p.ringY0(), p.ringY1(), p.ringX1(), p.ringY0() + 0.2,
              p.ringY1() - 0.2);
  // Central block, split by the cross corridor into two rooms with a door each.
  const double m0 = p.xm - p.c / 2, m1 = p.xm + p.c / 2;
  addWallX(p.coreY0(), p.coreX0(), m0, corridorWall);
  addWallX(p.coreY0(), m1, p.coreX1(), corridorWall);
  addWallX(p.coreY1(), p.coreX0(), m0, corridorWall);
  addWallX(p.coreY1(), m1, p.coreX1(), corridorWall);
  addWallY(p.coreX0(), p.coreY0(), p.coreY1(), corridorWall);
  addWallY(p.coreX1(), p.coreY0(), p.coreY1(), corridorWall);
  addWallY(m0, p.coreY0(), p.coreY1(), corridorWall);
  addWallY(m1, p.coreY0(), p.coreY1(), corridorWall);
  addDoorX(p.coreY0(), p.coreX0() + 0.3, m0 - 0.3);
  addDoorX(p.coreY1(), m1 + 0.3, p.coreX1() - 0.3);
  addRoom({p.coreX0(), p.coreY0(), m0, p.coreY1()});
  addRoom({m1, p.coreY0(), p.coreX1(), p.coreY1()});
  addPillars(p);
  for (std::size_t k = 0; k < out_.floors.size(); ++k) {
    if (!out_.floors[k].corridor) addFurniture(out_.floors[k].box);
  }
  // Route: a figure-eight along the corridor centre lines (both loops of the plan).
  const double xl = p.ringX0() + p.c / 2, xr = p.ringX1() - p.c / 2;
  const double yb = p.ringY0() + p.c / 2, yt = p.ringY1() - p.c / 2;
  const Eigen::Vector2d start{p.xm, 0.5 * (yb + yt)};
  const std::vector<Eigen::Vector2d> corners{start,      {p.xm, yb}, {xr, yb}, {xr, yt},
                                             {p.xm, yt}, {p.xm, yb}, {xl, yb}, {xl, yt},
                                             {p.xm, yt}, start};
  for (const auto& c : corners) out_.route.push_back(toWorld(c, start));
  for (auto& f : out_.floors) f.box = toWorld(f.box, start);
  for (auto& s : out_.solids) s.box = toWorld(s.box, start);
  for (auto& o : out_.openings) o = toWorld(o, start);
  out_.extent = toWorld(Box{-kWall, -kWall, p.w + kWall, p.h + kWall}, start);
  out_.loopCount = 2;
  return std::move(out_);
}

}  // namespace

Layout generateLayout(std::uint64_t seed) {
  return Builder(seed).build();
}

}  // namespace pfslam::sim
