#pragma once
// RunHistory: the per-step record of one engine's run, for the N_eff, timing and
// error figures (widgets/scene/charts.h) and run reports. Plain data, no Qt/VTK.
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "slam/snapshot.h"

namespace pfslam {

struct RunHistoryEntry {
  StepStats stats;
  // Error of stats.bestPose against the ground truth at stats.t: position in metres,
  // heading in radians (absolute, wrapped to [0, π]). NaN when no ground truth.
  double positionError = std::numeric_limits<double>::quiet_NaN();
  double headingError = std::numeric_limits<double>::quiet_NaN();
};

struct RunHistory {
  std::string engine;             // "pf", "dr", ...
  std::size_t particleCount = 0;  // N, for the N_eff axis (0 = unknown)
  std::vector<RunHistoryEntry> entries;

  void add(const StepStats& stats, double positionError = std::numeric_limits<double>::quiet_NaN(),
           double headingError = std::numeric_limits<double>::quiet_NaN()) {
    entries.push_back({stats, positionError, headingError});
  }
  bool hasErrors() const {
    for (const RunHistoryEntry& e : entries)
      if (std::isfinite(e.positionError)) return true;
    return false;
  }
};

}  // namespace pfslam
