#pragma once
// Occupancy-grid and scan-preparation options (reports 000–004).
#include <cmath>

#include "common/option_schema.h"

namespace pfslam {

// Log-odds occupancy grid (Thrun et al., Probabilistic Robotics §9.2): each beam adds
// logOddsHit at its endpoint cell and subtracts logOddsMiss along the ray (Bresenham),
// each cell clamped to [logOddsMin, logOddsMax]; probability p = 1/(1 + e^-l).
struct MappingOptions {
  // Hard bounds: resolution 1 mm … 10 m per cell; initialSize and growMargin at most
  // 10 km (whether the grid then fits in memory is slam/memory_estimate.h's check).
  static constexpr double kMinResolution = 0.001, kMaxResolution = 10.0, kMaxSide = 10000.0;
  double resolution = 0.05;                  // metres per cell
  double initialSize = 20.0;                 // metres, side of the square grid at the start
  double growMargin = 10.0;                  // metres added beyond what must fit when growing
  double logOddsHit = std::log(4.0);         // trust in a hit: p(hit | occupied) = 0.8
  double logOddsMiss = std::log(4.0);        // subtracted for each traversed free cell
  double logOddsMin = -4.0 * std::log(4.0);  // clamps (report 003 thresholds at ±4 log 4)
  double logOddsMax = 4.0 * std::log(4.0);
  double occupiedThreshold = 0.65;  // p above: occupied (binarised map, export)
  double freeThreshold = 0.35;      // p below: free; between: unknown
  // A beam with a return leaves alone the occupied cells among the last hitGuardCells
  // cells of its ray before the endpoint (Bresenham steps, i.e. cells along the ray's
  // major axis); 0 = every traversed cell takes the miss. A ray grazing a wall (a
  // corridor's side wall seen far ahead) runs within a cell of the wall for
  // cell / tan(incidence) metres before its endpoint (1 m at 3°) and, without the guard,
  // erases the wall that earlier scans hit there: the wall is then mapped only ahead of the
  // newest endpoints, and matching against it pulls every pose back along the corridor
  // (long-corridor scenarios: rbpf under-travelled a 114 m corridor by 1.5-2.8 m, the
  // odometry's own scale error being 3.4 m). The guard's cells are inside the beam's
  // footprint on the surface it hit: no evidence that they are free.
  int hitGuardCells = 0;
  static constexpr int kMaxHitGuardCells = 1000;
  // Map update only after motion (GMapping's linearUpdate/angularUpdate, Grisetti et al.
  // 2007; report 002 skips stationary steps): a scan is integrated only once the pose
  // has moved ≥ updateDistance (m) or turned ≥ updateAngle (rad) since the last
  // integrated scan; the first scan is always integrated. A 0 disables that criterion;
  // both 0 = every scan is integrated.
  double updateDistance = 0.0;
  double updateAngle = 0.0;
};

// Which beams of a scan are used and how they are placed in the body frame.
struct ScanOptions {
  double minRange = 0.1;   // metres; shorter returns are dropped
  double maxRange = 30.0;  // metres; returns at or beyond are "no return" (also the scan's own max)
  static constexpr int kMaxBeamStride = 10000;
  int beamStride = 1;  // use every n-th beam (decimation), 1 … kMaxBeamStride
  // Beams with no return clear free space along the ray up to this distance (metres);
  // 0 skips them: only beams with a return update the map.
  double noReturnClearDistance = 0.0;
  // Humanoid head (THOR): drop points whose world height is at or below groundHeight
  // (metres) after rotating them by head pitch and neck yaw.
  bool removeGround = true;
  double groundHeight = 0.1;
};

// The schema rows (keys relative to the "mapping" and "scan" objects).
const OptionTable<MappingOptions>& mappingOptionTable();
const OptionTable<ScanOptions>& scanOptionTable();
nlohmann::json toJson(const MappingOptions& options);
nlohmann::json toJson(const ScanOptions& options);

}  // namespace pfslam
