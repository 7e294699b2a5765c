#pragma once
// FinishedRun: what the worker hands to the GUI when a run reaches its end — the run's
// record (core/runs: settings, trajectories, error series, scores) and the engines' last
// snapshots (for the Runs panel's map thumbnail).
#include <memory>

#include "runs/run_record.h"
#include "slam/snapshot.h"

namespace pfslam {

struct FinishedRun {
  RunRecordPtr record;
  SnapshotPtr primary;
  SnapshotPtr compared;  // null when the run had one engine
};

using FinishedRunPtr = std::shared_ptr<const FinishedRun>;

}  // namespace pfslam
