#pragma once
// The local backend: a bounded pool of worker processes, one `pfslam run` per run
// (DESIGN.md, Sweeps). Runs whose report.json exists are skipped (resume after Ctrl+C, a
// crash or a node failure); a failed run leaves DIR/failed/<id>.json (exit status, signal,
// stderr tail) and the others go on. Without keepTrajectories only report.json and
// process.json stay in a finished run's folder.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sweep/sweep_plan.h"

namespace pfslam::sweep {

struct LocalRunOptions {
  std::filesystem::path pfslam;  // the pfslam executable
  std::size_t jobs = 1;          // worker processes at once
  bool keepTrajectories = false;
  // When set, and while the sweep process has one thread, each run is a fork of it that
  // calls inProcess(arguments of `pfslam run`) and exits with its result, instead of a
  // new `pfslam` program (run_process.h: no executable to load per run).
  std::function<int(const std::vector<std::string>&)> inProcess;
};

struct SweepProgress {
  std::size_t total = 0;    // runs of this invocation (shard)
  std::size_t skipped = 0;  // already done before this invocation
  std::size_t done = 0;     // finished now (successfully)
  std::size_t failed = 0;
  std::size_t running = 0;
  double elapsedSeconds = 0.0;
  // Estimated seconds left: elapsed / finished × remaining (-1 until one finished).
  double etaSeconds() const;
};

// Runs `runs` into layout.root; `progress` is called after every start and finish.
// Returns the final counts.
SweepProgress runLocally(const std::vector<SweepRun>& runs, const SweepSpec& spec,
                         const SweepLayout& layout, const LocalRunOptions& options,
                         const std::function<void(const SweepProgress&)>& progress);

// A one-line progress bar with ETA ("[#####.....] 12/200 done, 1 failed, 2 running, ETA 3m10s").
std::string progressLine(const SweepProgress& p);

}  // namespace pfslam::sweep
