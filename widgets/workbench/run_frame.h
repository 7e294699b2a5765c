#pragma once
// RunFrame: what the SLAM worker hands to the GUI after a step — the immutable
// snapshots of the primary engine and of the compared engine over the same events
// (DESIGN.md, Threading), plus the run's progress. Which engines they are (pf, rbpf or
// dr: the primary defaults to pf, the compared to dr) is each snapshot's `engine`.
#include <cstddef>
#include <memory>
#include <vector>

#include "slam/snapshot.h"

namespace pfslam {

struct RunFrame {
  SnapshotPtr primary;    // the primary engine; null before the first step
  SnapshotPtr compared;   // the compared engine; null when the session has none
  std::size_t done = 0;   // events consumed
  std::size_t total = 0;  // events in the run's time range
  double t = 0.0;         // dataset clock of the last event, seconds
  double tBegin = 0.0;    // dataset clock of the first / last event of the run
  double tEnd = 0.0;
};

// Statistics of the steps since the previous batch (one entry per event consumed),
// for the plots: the primary and the compared engine's StepStats, index-aligned.
// `restart`: the first batch of a new run (the receiver clears what it collected).
struct StepBatch {
  std::vector<StepStats> primary;
  std::vector<StepStats> compared;
  bool restart = false;
  std::size_t particleCount = 0;  // N of the filter, for the N_eff axis
};

using RunFramePtr = std::shared_ptr<const RunFrame>;
using StepBatchPtr = std::shared_ptr<const StepBatch>;

}  // namespace pfslam
