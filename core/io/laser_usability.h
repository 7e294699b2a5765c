#pragma once
// Whether a dataset's laser is one the SLAM engines can use: enough valid beams per scan
// and a wide enough field of view for a scan to fix the pose (a narrow or sparse scan
// matches equally well along a corridor and rotated). Checked when a dataset is opened
// for a run, so a log the engines cannot use is refused with the count instead of
// giving a meaningless trajectory.
#include <cstddef>

#include "data/dataset.h"

namespace pfslam {

inline constexpr std::size_t kMinValidBeams = 30;  // valid beams per scan (median)
inline constexpr double kMinLaserFovDeg = 60.0;    // first to last beam, degrees

struct LaserUsability {
  std::size_t scans = 0;
  std::size_t beams = 0;             // beams per scan (the most of any scan)
  std::size_t medianValidBeams = 0;  // valid beams per scan, median over the scans
  double fovDeg = 0.0;               // first to last beam of the widest scan, degrees
};

LaserUsability laserUsability(const Dataset& d);

// Throws DataError naming the dataset and the count when the dataset has scans but
// fewer than kMinValidBeams valid beams per scan (median) or a field of view below
// kMinLaserFovDeg. A dataset without scans passes (nothing to judge).
void checkLaserUsable(const Dataset& d);

}  // namespace pfslam
