#pragma once
// HistoryRecorder: a SlamEngine decorator that forwards every call to the engine it
// wraps and appends each step's StepStats, with the error against the dataset's ground
// truth when it has one, to a RunHistory (for the N_eff, timing and error figures).
#include <memory>

#include "slam/run_history.h"
#include "slam/slam_engine.h"

namespace pfslam {

class HistoryRecorder : public SlamEngine {
 public:
  HistoryRecorder(std::unique_ptr<SlamEngine> inner, std::shared_ptr<RunHistory> history,
                  std::size_t particleCount = 0);

  std::string name() const override { return inner_->name(); }
  void reset(DatasetPtr dataset) override;
  StepStats step(const Event& event) override;
  SnapshotPtr snapshot() const override { return inner_->snapshot(); }

 private:
  std::unique_ptr<SlamEngine> inner_;
  std::shared_ptr<RunHistory> history_;
  DatasetPtr dataset_;
  std::size_t groundTruthCursor_ = 0;
};

// Position (m) and heading (rad, in [0, π]) error of `pose` against the ground truth
// interpolated at time t; NaN when t is outside the reference. `cursor` speeds up
// monotone queries (start at 0).
void groundTruthError(const std::vector<TimedPose>& reference, double t, const Pose2& pose,
                      std::size_t& cursor, double& positionError, double& headingError);

}  // namespace pfslam
