#pragma once
// The live workers of a sweep folder (DESIGN.md, Sweeps): every `pfslam sweep` process
// that runs runs (a local sweep, a shard, a Slurm array task) lists the runs it still has
// to do in DIR/workers/<host>-<pid>.json and holds an flock on that file until it ends,
// so `sweep status` tells runs queued in a live worker (pending) from runs nobody will
// run (interrupted) without asking a scheduler. A worker killed with SIGKILL leaves its
// file unlocked: it counts for nothing, and the next worker removes it.
#include <set>
#include <string>
#include <vector>

#include "sweep/sweep_plan.h"

namespace pfslam::sweep {

class WorkerRecord {
 public:
  // Writes the record of this process with the ids of `todo` and locks it; removes
  // unlocked records of dead workers.
  WorkerRecord(const SweepLayout& layout, const std::vector<const SweepRun*>& todo);
  ~WorkerRecord();  // removes the record (the lock goes with the descriptor)
  WorkerRecord(const WorkerRecord&) = delete;
  WorkerRecord& operator=(const WorkerRecord&) = delete;

 private:
  std::string file_;
  int fd_ = -1;
};

// The run ids listed by live (locked) worker records of the folder.
std::set<std::string> runsOfLiveWorkers(const SweepLayout& layout);

}  // namespace pfslam::sweep
