#pragma once
// SnapshotHistory: the recorded frames the timeline scrubs over. A frame is kept every
// `stride` steps; when the estimated memory exceeds the budget (default 512 MiB) the
// stride doubles and every other kept frame is dropped, so a run of any length keeps
// between budget/2 and budget bytes of history at an evenly spaced step interval.
// Memory per frame = particles + weights + trajectory + scan + the grid (counted once
// per distinct grid, since consecutive snapshots may share one).
//
// Thread safety: the worker adds, the GUI reads; one mutex guards the list and is held
// only to copy or move shared pointers (DESIGN.md, Threading).
#include <cstddef>
#include <mutex>
#include <optional>
#include <vector>

#include "workbench/run_frame.h"

namespace pfslam {

class SnapshotHistory {
 public:
  static constexpr std::size_t kDefaultBudgetBytes = std::size_t{512} << 20;

  explicit SnapshotHistory(std::size_t budgetBytes = kDefaultBudgetBytes);

  // Forgets every frame; the next run records every `initialStride`-th step.
  void clear(std::size_t initialStride = 1);
  // True when the frame after `step` (events consumed) should be recorded.
  bool wants(std::size_t step) const;
  // Records a frame (its `done` is the step); thins the list when over budget.
  void add(const RunFramePtr& frame);

  std::size_t size() const;
  std::size_t stride() const;
  std::size_t bytes() const;
  std::size_t budgetBytes() const { return budget_; }
  // The i-th recorded frame (oldest first), or null when out of range.
  RunFramePtr at(std::size_t i) const;
  // The index of the latest frame with done <= step.
  std::optional<std::size_t> indexAtOrBefore(std::size_t step) const;
  // The index of the latest frame shown at or before dataset time t (s); the first
  // frame when t precedes them all; empty when nothing is recorded.
  std::optional<std::size_t> indexAtOrBeforeTime(double t) const;

  // Estimated heap bytes of one snapshot without its grid and texture.
  static std::size_t snapshotBytes(const Snapshot& s);
  static std::size_t gridBytes(const GridImage& g);

 private:
  void thinLocked();
  std::size_t recountLocked() const;

  mutable std::mutex mutex_;
  std::vector<RunFramePtr> frames_;
  std::size_t stride_ = 1;
  std::size_t bytes_ = 0;
  std::size_t budget_;
};

}  // namespace pfslam
