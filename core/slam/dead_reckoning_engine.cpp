#include "slam/dead_reckoning_engine.h"

#include <chrono>

#include "common/elapsed_ms.h"
#include "motion/motion_model.h"

namespace pfslam {

DeadReckoningEngine::DeadReckoningEngine(const SlamOptions& options)
    : options_(options), map_(options, GridRasters::None) {}  // never matched against

void DeadReckoningEngine::reset(DatasetPtr dataset) {
  dataset_ = std::move(dataset);
  map_.reset();
  pose_ = Pose2{};
  steps_ = 0;
  lastPoseT_ = -1e300;
  last_ = StepStats{};
}

StepStats DeadReckoningEngine::step(const Event& event) {
  StepStats stats;
  stats.step = steps_++;
  stats.t = event.t;
  stats.neff = 1.0;
  const auto start = std::chrono::steady_clock::now();
  if (event.kind == EventKind::Motion) {
    pose_ = predictPose(pose_, motionIncrement(event.motion));
    if (dataset_ && dataset_->scans.empty() && event.t - lastPoseT_ >= kPoseIntervalS) {
      map_.addPose(event.t, pose_);
      lastPoseT_ = event.t;
    }
    stats.predictMs = elapsedMs(start);
  } else if (event.kind == EventKind::Scan && dataset_) {
    map_.prepare(*dataset_, event.index);
    map_.integrate(event.t, pose_);
    stats.updated = true;
    stats.mapMs = elapsedMs(start);
  }
  stats.bestPose = pose_;
  last_ = stats;
  return stats;
}

SnapshotPtr DeadReckoningEngine::snapshot() const {
  auto s = std::make_shared<Snapshot>();
  s->engine = name();
  s->step = steps_;
  s->t = last_.t;
  s->bestPose = pose_;
  s->particles = {pose_};
  s->weights = {1.0};
  s->last = last_;
  map_.fillSnapshot(*s, pose_);
  return s;
}

}  // namespace pfslam
