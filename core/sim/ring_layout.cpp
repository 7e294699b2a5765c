#include "sim/ring_layout.h"

#include <algorithm>

#include "common/error.h"

namespace pfslam::sim {
namespace {

constexpr double kWallHeight = 2.4;  // metres
constexpr double kDoor = 1.0;        // metres
const cv::Vec3b kWallColour{200, 205, 210};

// A corridor wall face: the points p(s) = origin + s·along for s in [0, length], with
// `into` the unit normal pointing from the corridor into the solid.
struct WallFace {
  Eigen::Vector2d origin, along, into;
  double length;
};

Box boxOf(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return {std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()),
          std::max(a.y(), b.y())};
}

// A box spanning [s0, s1] along the face and [d0, d1] into the solid.
Box faceBox(const WallFace& f, double s0, double s1, double d0, double d1) {
  return boxOf(f.origin + s0 * f.along + d0 * f.into, f.origin + s1 * f.along + d1 * f.into);
}

// A feature centred at s along face f; a room behind a door is at most `roomDepth` deep
// (when that leaves less than 2 m the door becomes an alcove).
void addFeature(Layout& out, const WallFace& f, double s, bool pillars, double roomDepth,
                SimRandom& rng) {
  const int kinds = pillars ? 3 : 2;
  int kind = rng.uniformInt(0, kinds - 1);
  if (kind == 1 && roomDepth < 2.5) kind = 0;
  switch (kind) {
    case 0: {  // alcove
      const double w = rng.uniform(1.0, 2.5), d = rng.uniform(0.5, 1.0);
      out.openings.push_back(faceBox(f, s - 0.5 * w, s + 0.5 * w, -0.01, d));
      break;
    }
    case 1: {  // door through a 0.2 m wall into a room
      const double w = rng.uniform(2.5, 4.0), d = rng.uniform(2.0, std::min(3.5, roomDepth - 0.2));
      out.openings.push_back(faceBox(f, s - 0.5 * kDoor, s + 0.5 * kDoor, -0.01, 0.21));
      out.openings.push_back(faceBox(f, s - 0.5 * w, s + 0.5 * w, 0.2, 0.2 + d));
      ++out.roomCount;
      break;
    }
    default:  // pillar against the wall, standing into the corridor
      out.solids.push_back(
          {faceBox(f, s - 0.15, s + 0.15, -0.3, 0.01), {150, 150, 155}, kWallHeight});
      break;
  }
}

}  // namespace

Layout ringLayout(const RingLayoutOptions& o, SimRandom& rng) {
  const double c = o.corridorWidth, L = o.length, D = o.depth, B = o.wallBand;
  if (!(c > 0.5 && D > c + 5.0 && L > D && o.minSpacing > 0.0 && o.maxSpacing >= o.minSpacing)) {
    throw ConfigError("sim ring layout: expected depth > corridor width + 5 m, length > depth");
  }
  Layout out;
  out.corridorWidth = c;
  out.loopCount = 1;
  const double x0 = -0.5 * L, x1 = 0.5 * L, y0 = 0.0, y1 = D, h = 0.5 * c;
  out.extent = {x0 - h - B, y0 - h - B, x1 + h + B, y1 + h + B};
  const FloorStyle tiles{FloorPattern::Tiles, {205, 205, 200}, {150, 150, 145}, 0.6, true};
  out.floors.push_back({out.extent, tiles, true});
  // Solids: the outer band (four boxes) and the inner block.
  const Box& e = out.extent;
  out.solids.push_back({{e.x0, e.y0, e.x1, y0 - h}, kWallColour, kWallHeight});
  out.solids.push_back({{e.x0, y1 + h, e.x1, e.y1}, kWallColour, kWallHeight});
  out.solids.push_back({{e.x0, y0 - h, x0 - h, y1 + h}, kWallColour, kWallHeight});
  out.solids.push_back({{x1 + h, y0 - h, e.x1, y1 + h}, kWallColour, kWallHeight});
  out.solids.push_back({{x0 + h, y0 + h, x1 - h, y1 - h}, kWallColour, kWallHeight});
  // The four corridor legs, each with its outer and inner wall face, clear of the
  // corners by a corridor width + 1 m. Features are spaced along a leg (on either face).
  const double m = c + 1.0;
  struct Leg {
    WallFace outer, inner;
  };
  const std::vector<Leg> legs{
      {{{x0 + m, y0 - h}, {1, 0}, {0, -1}, L - 2 * m},
       {{x0 + m, y0 + h}, {1, 0}, {0, 1}, L - 2 * m}},
      {{{x0 + m, y1 + h}, {1, 0}, {0, 1}, L - 2 * m},
       {{x0 + m, y1 - h}, {1, 0}, {0, -1}, L - 2 * m}},
      {{{x0 - h, y0 + m}, {0, 1}, {-1, 0}, D - 2 * m},
       {{x0 + h, y0 + m}, {0, 1}, {1, 0}, D - 2 * m}},
      {{{x1 + h, y0 + m}, {0, 1}, {1, 0}, D - 2 * m},
       {{x1 - h, y0 + m}, {0, 1}, {-1, 0}, D - 2 * m}},
  };
  // Rooms behind an inner face stay within half the block, so none cuts through it.
  const double innerRoomDepth = 0.5 * (D - c) - 0.5;
  for (const Leg& leg : legs) {
    for (double s = rng.uniform(0.3, 1.0) * o.minSpacing; s < leg.outer.length - 1.5;
         s += rng.uniform(o.minSpacing, o.maxSpacing)) {
      const bool inner = rng.chance(0.5);
      addFeature(out, inner ? leg.inner : leg.outer, s, o.pillars, inner ? innerRoomDepth : 3.5,
                 rng);
    }
  }
  out.route = {{0.0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}, {0.0, y0}};
  return out;
}

}  // namespace pfslam::sim
