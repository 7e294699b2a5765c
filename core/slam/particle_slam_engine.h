#pragma once
// ParticleSlamEngine ("pf"): particle-filter SLAM with one shared map (the method of the
// ECE276A course reports 000–004):
//  - predict: every particle composes the noisy motion increment (motion/motion_model.h)
//    drawn from its own random stream (seed, step, particle index);
//  - update: laser-grid correlation of the scan against the map for every particle (in
//    parallel, TBB), the particle moves to its best cell/yaw shift and its weight is
//    multiplied by softmax(score / temperature) (log weights, normalised);
//  - map: the scan is integrated into the single occupancy grid at the pose of the
//    particle with the largest weight; the first scan maps at the initial pose (report 004);
//    with mapping.updateDistance/updateAngle only after that much motion since the last
//    integrated scan (EngineMap), so scans are matched against a map built from earlier,
//    independent poses rather than one that follows the pose error scan by scan;
//  - resample when N_eff = 1/Σw² < ratio·N;
//  - with filter.skipStationary, a scan after no odometry motion is neither matched,
//    weighed nor resampled on; with correlation.wideMatch, a poor local match is
//    followed by the wide-window search (wideRecover());
//  - the scan is integrated into the map at the best particle; the pose reported and
//    texture-mapped is estimate(): the best particle, or with filter.estimateRadius the
//    weighted mean of the particles around it (filter/local_mean.h).
// Weights, normalisation, N_eff, resampling and keep-the-best are the filter skeleton
// shared with "rbpf" (filter/particle_filter.h).
#include <memory>
#include <vector>

#include "filter/particle_filter.h"
#include "mapping/revisit_stamps.h"
#include "observation/correlation_matcher.h"
#include "slam/engine_map.h"
#include "slam/slam_engine.h"
#include "texture/texture_feed.h"

namespace pfslam {

class ParticleSlamEngine : public SlamEngine {
 public:
  explicit ParticleSlamEngine(const SlamOptions& options);
  ~ParticleSlamEngine() override;

  std::string name() const override { return "pf"; }
  void reset(DatasetPtr dataset) override;
  StepStats step(const Event& event) override;
  SnapshotPtr snapshot() const override;

  const ParticleSet<Pose2>& particles() const { return filter_.set(); }
  const EngineMap& map() const { return map_; }
  const SlamOptions& options() const { return options_; }
  // The pose the cloud stands for now (FilterOptions::estimateRadius): the trajectory
  // records it and the texture map is built at it (the occupancy map at the best particle).
  Pose2 estimate() const;
  // Scans at which the wide-window match moved the cloud (CorrelationOptions::wideMatch).
  std::size_t wideRecoveries() const { return wideRecoveries_; }
  // Scans at which the revisit trigger ran the wide match
  // (CorrelationOptions::wideRevisitDistance).
  std::size_t revisits() const { return revisits_; }

 private:
  void predict(const MotionInput& motion, std::size_t step, StepStats& stats);
  void update(const Event& event, StepStats& stats);
  void correlate(StepStats& stats);
  // CorrelationOptions::wideMatch: moves the cloud onto the wide match of the best
  // particle when its local match explains too few endpoints, or at a revisit.
  void wideRecover();
  // Whether the best particle's scan, leaving what it just visited, runs into map
  // visited long ago (at most once per CorrelationOptions::wideRevisitDistance).
  bool revisitDue();
  // CorrelationOptions::wideOldMap at a revisit: the loop-closing match of the best
  // particle on the old map (oldMapMatch); moves the cloud when it clearly beats the
  // local match and every distinct pose there (OldMapMatch::closes).
  void closeLoop();
  // Moves every particle rigidly so that `best` lands on `recovered` (a wide or
  // loop-closing match) and counts a recovery.
  void moveCloud(const Pose2& best, const Pose2& recovered);
  void resampleIfNeeded(std::size_t step, StepStats& stats);
  // RGB-D and stereo frames: no SLAM update (StepStats::updated stays false). A frame is
  // texture-mapped at the best particle's pose at its time: interpolated between the
  // best poses of the scans around it (so it waits for the next scan), or the current,
  // predicted pose when no scan precedes or follows it.
  void imageStep(const Event& event, StepStats& stats);
  void flushImages(StepStats& stats);

  struct Workspaces;
  SlamOptions options_;
  CorrelationMatcher matcher_;
  DatasetPtr dataset_;
  EngineMap map_;
  ParticleFilter<Pose2> filter_;
  std::vector<MatchResult> matches_;
  std::unique_ptr<Workspaces> workspaces_;
  std::size_t steps_ = 0;
  std::size_t wideRecoveries_ = 0;
  std::size_t revisits_ = 0;
  bool movedSinceScan_ = true;  // a motion event since the last scan moved (skipStationary)
  double pathLength_ = 0.0;     // metres of odometry travelled (the revisit stamps)
  double lastRevisit_ = 0.0;    // pathLength_ at the last revisit trigger
  RevisitStamps stamps_;
  StepStats last_;
  TextureFeed texture_;
};

}  // namespace pfslam
