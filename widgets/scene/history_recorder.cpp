#include "scene/history_recorder.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace pfslam {

HistoryRecorder::HistoryRecorder(std::unique_ptr<SlamEngine> inner,
                                 std::shared_ptr<RunHistory> history, std::size_t particleCount)
    : inner_(std::move(inner)), history_(std::move(history)) {
  history_->engine = inner_->name();
  history_->particleCount = particleCount;
}

void HistoryRecorder::reset(DatasetPtr dataset) {
  dataset_ = dataset;
  groundTruthCursor_ = 0;
  history_->entries.clear();
  inner_->reset(std::move(dataset));
}

StepStats HistoryRecorder::step(const Event& event) {
  const StepStats stats = inner_->step(event);
  double position = std::numeric_limits<double>::quiet_NaN(), heading = position;
  if (dataset_ && dataset_->groundTruth && stats.updated)
    groundTruthError(dataset_->groundTruth->poses, stats.t, stats.bestPose, groundTruthCursor_,
                     position, heading);
  history_->add(stats, position, heading);
  return stats;
}

void groundTruthError(const std::vector<TimedPose>& reference, double t, const Pose2& pose,
                      std::size_t& cursor, double& positionError, double& headingError) {
  positionError = headingError = std::numeric_limits<double>::quiet_NaN();
  if (reference.size() < 2 || t < reference.front().t || t > reference.back().t) return;
  if (cursor >= reference.size() - 1 || reference[cursor].t > t) cursor = 0;
  while (cursor + 2 < reference.size() && reference[cursor + 1].t < t) ++cursor;
  const TimedPose& a = reference[cursor];
  const TimedPose& b = reference[cursor + 1];
  const double span = b.t - a.t;
  const Pose2 truth = interpolate(a.pose, b.pose, span > 0.0 ? (t - a.t) / span : 0.0);
  positionError = std::hypot(pose.x - truth.x, pose.y - truth.y);
  headingError = std::abs(std::remainder(pose.theta - truth.theta, 2.0 * std::numbers::pi));
}

}  // namespace pfslam
