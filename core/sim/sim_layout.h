#pragma once
// SimLayout: the floor plan of a procedurally generated indoor world, as axis-aligned
// boxes in the world frame (metres). A ring corridor runs round a central block that a
// cross corridor splits in two (so the corridors hold two loops); rooms line the
// outside of the ring and fill the two central blocks, each with a door onto a
// corridor; furniture stands in the rooms and pillars along the corridor walls.
// The robot's route is a figure-eight through the corridors that starts and ends at
// the world origin heading +x (the layout is placed so), so the true start pose is
// the identity, as every dead-reckoning or SLAM estimate assumes.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace pfslam::sim {

// An axis-aligned box [x0, x1] × [y0, y1] in metres, world frame.
struct Box {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
  }
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

enum class FloorPattern { Tiles, Checker, Stripes, Planks, Rug };

// How a floor area is painted: two colours (BGR) and a spatial period (metres).
struct FloorStyle {
  FloorPattern pattern = FloorPattern::Tiles;
  cv::Vec3b colourA{200, 200, 200};
  cv::Vec3b colourB{120, 120, 120};
  double period = 0.5;
  bool alongX = true;  // stripes/planks run along world x (else y)
};

struct FloorArea {
  Box box;
  FloorStyle style;
  bool corridor = false;
};

// A solid obstacle (wall, pillar, furniture) of the given height and colour (BGR).
struct Solid {
  Box box;
  cv::Vec3b colour{200, 200, 200};
  double height = 2.4;  // metres
};

struct Layout {
  Box extent;                          // building outline, walls included
  std::vector<FloorArea> floors;       // painted in order (later areas on top)
  std::vector<Solid> solids;           // walls, pillars, furniture
  std::vector<Box> openings;           // door gaps carved out of the solids
  std::vector<Eigen::Vector2d> route;  // closed route: corner points, first == last
  double corridorWidth = 2.0;          // metres
  int roomCount = 0;
  int loopCount = 0;  // independent corridor loops (cycle rank)
};

// Generates the layout for `seed` (same seed → same layout).
Layout generateLayout(std::uint64_t seed);

}  // namespace pfslam::sim
