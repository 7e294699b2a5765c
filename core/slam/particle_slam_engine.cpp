#include "slam/particle_slam_engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <tbb/enumerable_thread_specific.h>

#include "common/elapsed_ms.h"
#include "common/parallel_for.h"
#include "filter/local_mean.h"
#include "motion/motion_model.h"
#include "observation/shift_degeneracy.h"

namespace pfslam {
namespace {

using Clock = std::chrono::steady_clock;

bool revisitsOn(const CorrelationOptions& o) {
  return o.wideMatch && o.wideRevisitDistance > 0.0;
}

}  // namespace

struct ParticleSlamEngine::Workspaces {
  tbb::enumerable_thread_specific<CorrelationWorkspace> perThread;
};

ParticleSlamEngine::ParticleSlamEngine(const SlamOptions& options)
    : options_(options),
      matcher_(options.correlation),
      map_(options),
      filter_(options.filter, options.seed),
      workspaces_(std::make_unique<Workspaces>()) {}

ParticleSlamEngine::~ParticleSlamEngine() = default;

void ParticleSlamEngine::reset(DatasetPtr dataset) {
  dataset_ = std::move(dataset);
  map_.reset();
  filter_.reset(Pose2{});
  matches_.assign(options_.filter.particles, MatchResult{});
  steps_ = 0;
  wideRecoveries_ = 0;
  revisits_ = 0;
  pathLength_ = lastRevisit_ = 0.0;
  movedSinceScan_ = true;
  stamps_.clear();
  last_ = StepStats{};
  texture_.reset(options_.texture, options_.mapping.resolution, dataset_);
}

StepStats ParticleSlamEngine::step(const Event& event) {
  StepStats stats;
  stats.step = steps_;
  stats.t = event.t;
  switch (event.kind) {
    case EventKind::Motion:
      predict(event.motion, steps_, stats);
      break;
    case EventKind::Scan:
      update(event, stats);
      break;
    case EventKind::Rgbd:
    case EventKind::Stereo:
      imageStep(event, stats);
      break;
  }
  ++steps_;
  // N_eff as the update left it: when it triggered resampling, resampleIfNeeded()
  // already recorded the value before the weights were reset.
  if (!stats.resampled) stats.neff = filter_.effectiveSampleSize();
  stats.bestPose = estimate();
  last_ = stats;
  return stats;
}

void ParticleSlamEngine::predict(const MotionInput& motion, std::size_t step, StepStats& stats) {
  const auto start = Clock::now();
  const Pose2 increment = motionIncrement(motion);
  pathLength_ += std::hypot(increment.x, increment.y);
  if (!isStationary(increment, options_.motion)) movedSinceScan_ = true;
  auto& poses = filter_.states();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    RandomStream random(options_.seed, step, i);
    poses[i] = predictPose(poses[i], sampleIncrement(increment, options_.motion, random));
  }
  stats.predictMs = elapsedMs(start);
}

void ParticleSlamEngine::update(const Event& event, StepStats& stats) {
  if (!dataset_) return;
  const PreparedScan& scan = map_.prepare(*dataset_, event.index);
  const bool first = map_.trajectory().empty();
  const bool skip = options_.filter.skipStationary && !movedSinceScan_;
  movedSinceScan_ = false;
  if (!first && !scan.hits.empty() && !skip) {
    correlate(stats);
  }
  const auto mapStart = Clock::now();
  const Pose2 pose = filter_.best();
  if (map_.integrate(event.t, pose, estimate()) && revisitsOn(options_.correlation))
    stamps_.stamp(scan.hits, pose, pathLength_, options_.correlation.wideRevisitRange);
  stats.mapMs = elapsedMs(mapStart);
  stats.updated = true;
  if (!first && !skip) resampleIfNeeded(stats.step, stats);
  flushImages(stats);
}

void ParticleSlamEngine::correlate(StepStats& stats) {
  const auto start = Clock::now();
  const auto& hits = map_.preparedScan().hits;
  const OccupancyGrid& grid = map_.grid();
  auto& poses = filter_.states();
  parallelForRange(0, poses.size(), 1, [&](std::size_t first, std::size_t last) {
    CorrelationWorkspace& work = workspaces_->perThread.local();
    for (std::size_t i = first; i != last; ++i)
      matches_[i] = matcher_.match(grid, hits, poses[i], work);
  });
  // w_i ← w_i · softmax(score_i / T): in log weights the softmax denominator is a
  // constant that normalise() removes.
  const double inverseTemperature = 1.0 / options_.correlation.temperature;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poses[i] = matches_[i].pose;
    filter_.weigh(i, matches_[i].score * inverseTemperature);
  }
  filter_.normalise();
  if (options_.correlation.wideMatch) wideRecover();
  stats.updateMs = elapsedMs(start);
}

void ParticleSlamEngine::wideRecover() {
  const CorrelationOptions& o = options_.correlation;
  const auto& hits = map_.preparedScan().hits;
  const OccupancyGrid& grid = map_.grid();
  const Pose2 best = filter_.best();
  const double before = nearOccupiedFraction(grid, hits, best);
  const bool atRevisit = before >= o.wideMatchBelow && revisitDue();
  if (before >= o.wideMatchBelow && !atRevisit) return;
  if (atRevisit) ++revisits_;
  if (atRevisit && o.wideOldMap) {
    closeLoop();
    return;
  }
  const WideMatchResult w = wideMatch(grid, hits, best, o.wide);
  if (w.meanScore < o.wideMinScore) return;
  // The local match at the recovered pose tells whether the scan fixes its position
  // there (only degeneracy awareness finds a direction it does not).
  std::optional<Eigen::Vector2d> flat;
  if (o.degeneracyRatio > 0.0)
    flat = matcher_.match(grid, hits, w.pose, workspaces_->perThread.local()).degenerate;
  const Pose2 target = withoutDegenerateMove(best, w.pose, flat);
  if (nearOccupiedFraction(grid, hits, target) <= before) return;
  moveCloud(best, target);
}

void ParticleSlamEngine::moveCloud(const Pose2& best, const Pose2& recovered) {
  // x_i ← x_rec ⊕ (x_best⁻¹ ⊕ x_i): the cloud keeps its shape around the recovered pose.
  for (Pose2& p : filter_.states()) p = recovered * Pose2::between(best, p);
  ++wideRecoveries_;
}

void ParticleSlamEngine::closeLoop() {
  const CorrelationOptions& o = options_.correlation;
  const Pose2 best = filter_.best();
  WideMatchOptions wide = o.wide;
  wide.linearWindow = o.wideOldMapWindow;
  const OldMapMatch m = oldMapMatch(map_.grid(), stamps_, map_.preparedScan().hits, best, best,
                                    wide, pathLength_ - o.wideRevisitDistance);
  if (!m.closes(o.wideOldMapMargin)) return;
  moveCloud(best, m.candidate.pose);
}

bool ParticleSlamEngine::revisitDue() {
  const CorrelationOptions& o = options_.correlation;
  if (!revisitsOn(o) || pathLength_ - lastRevisit_ < o.wideRevisitDistance) return false;
  const RevisitCounts n = stamps_.count(map_.preparedScan().hits, filter_.best(), 1,
                                        pathLength_ - o.wideRevisitDistance, o.wideRevisitRange);
  if (!n.revisit(o.wideRevisitFraction)) return false;
  lastRevisit_ = pathLength_;
  return true;
}

void ParticleSlamEngine::resampleIfNeeded(std::size_t step, StepStats& stats) {
  const auto start = Clock::now();
  const ResampleOutcome outcome = filter_.resampleIfDue(step);
  stats.neff = outcome.neff;
  stats.resampled = outcome.resampled;
  stats.resampleMs = elapsedMs(start);
}

void ParticleSlamEngine::imageStep(const Event& event, StepStats& stats) {
  stats.updated = false;
  stats.textureMs = texture_.onImage(event, !map_.trajectory().empty(), estimate());
}

void ParticleSlamEngine::flushImages(StepStats& stats) {
  if (!texture_.pending()) return;
  const auto& trajectory = map_.trajectory();
  const TimedPose& b = trajectory.back();
  const TimedPose& a = trajectory.size() > 1 ? trajectory[trajectory.size() - 2] : b;
  stats.textureMs = texture_.flush(a, b);
}

Pose2 ParticleSlamEngine::estimate() const {
  const double radius = options_.filter.estimateRadius;
  if (radius <= 0.0) return filter_.best();
  return localMean(filter_.states(), filter_.weights(), filter_.bestIndex(), radius);
}

SnapshotPtr ParticleSlamEngine::snapshot() const {
  auto s = std::make_shared<Snapshot>();
  s->engine = name();
  s->step = steps_;
  s->t = last_.t;
  s->bestPose = estimate();
  s->particles = filter_.states();
  s->weights = filter_.weights();
  s->last = last_;
  map_.fillSnapshot(*s, s->bestPose);
  s->texture = texture_.image();
  return s;
}

}  // namespace pfslam
