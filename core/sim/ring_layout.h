#pragma once
// Ring-corridor buildings for the `long-corridor` and `big-loop` stress scenarios: one
// rectangular corridor loop (width `corridorWidth`) round a solid inner block, inside a
// thick outer wall band. Its long sides run along x (length `length`, centre line to
// centre line), its short sides along y (`depth`). Along the corridor's walls, features
// are spaced `minSpacing`–`maxSpacing` metres apart, each one of: an alcove (a recess
// 0.5–1 m deep, 1–2.5 m wide), a door (1 m) into a room behind the wall, or, when
// `pillars` is set, a 0.3 m pillar against the wall. Between features the walls are
// flat, so a scan sees nothing that fixes its position along the corridor.
// The route is the corridor's centre line, starting at the middle of the lower long
// side (the world origin) heading +x, counter-clockwise.
#include <cstdint>

#include "sim/sim_layout.h"
#include "sim/sim_random.h"

namespace pfslam::sim {

struct RingLayoutOptions {
  double length = 100.0;       // metres, long sides (centre line)
  double depth = 10.0;         // metres, short sides (centre line)
  double corridorWidth = 2.0;  // metres
  double minSpacing = 10.0;    // metres between features along a wall
  double maxSpacing = 20.0;
  bool pillars = false;   // pillars as a third kind of feature
  double wallBand = 4.5;  // metres of solid outside the corridor (rooms fit in it)
};

// The layout; random choices (feature kinds, spacing, sizes) from `rng`.
Layout ringLayout(const RingLayoutOptions& options, SimRandom& rng);

}  // namespace pfslam::sim
