#pragma once
// RbpfEngine ("rbpf"): a Rao-Blackwellized particle filter for grid mapping, GMapping
// style (Grisetti, Stachniss, Burgard: "Improved techniques for grid mapping with
// Rao-Blackwellized particle filters", IEEE T-RO 2007):
//  - every particle carries its own map (mapping/tiled_grid.h, copy-on-write tiles) and
//    path (rbpf_particle.h);
//  - odometry is accumulated noise-free; the filter updates only after mapping.updateDistance
//    metres or mapping.updateAngle radians of odometry (or temporalUpdate seconds, or at a
//    turn faster than maxTurnRate); then, for every particle in parallel
//    (TBB, random stream per (seed, step, particle)), the improved proposal
//    (rbpf_proposal.h) draws its pose and its weight is multiplied by η^weightGain, and
//    the scan is integrated into its map at that pose;
//  - selective resampling when N_eff = 1/Σw² < filter.resampleRatio · N, with the
//    resampler filter.resampler chooses;
//  - the log weights, their normalisation, N_eff, the resampling decision and
//    keep-the-best are the filter skeleton shared with "pf" (filter/particle_filter.h),
//    the update gate is filter/motion_gate.h;
//  - the path records, per update, the drawn pose or (RbpfOptions::pathAtMean) the
//    proposal's mean; the particle's pose and map always follow the draw;
//  - every scan gets a pose: the best particle's path at the last update composed with
//    the motion since then — the odometry, refined (refineIntermediate) by Gauss–Newton
//    against the best particle's map (one match per scan, not per particle; the map is
//    not changed), so that the scans between updates do not carry the odometry's drift;
//    these matches run as tasks of the next update's parallel loop (PendingScan);
//  - camera frames are texture-mapped (texture/texture_feed.h) at the best particle's
//    pose for their time, as in the "pf" engine.
// Frames: odometry poses in the log's odometry frame, particle poses in the world frame
// (the first scan's body pose is the world origin).
#include <memory>
#include <vector>

#include "filter/motion_gate.h"
#include "filter/particle_filter.h"
#include "mapping/prepared_scan.h"
#include "slam/rbpf_options.h"
#include "slam/rbpf_particle.h"
#include "slam/slam_engine.h"
#include "slam/slam_options.h"
#include "texture/texture_feed.h"

namespace pfslam {

class RbpfEngine : public SlamEngine {
 public:
  explicit RbpfEngine(const SlamOptions& options);
  ~RbpfEngine() override;

  std::string name() const override { return "rbpf"; }
  void reset(DatasetPtr dataset) override;
  StepStats step(const Event& event) override;
  SnapshotPtr snapshot() const override;

  const std::vector<RbpfParticle>& particles() const { return filter_.states(); }
  std::size_t bestIndex() const { return filter_.bestIndex(); }
  std::size_t updates() const { return updateOdometry_.size(); }
  // Filter updates at which the revisit trigger ran the wide match
  // (RbpfOptions::wideRevisitDistance).
  std::size_t revisits() const { return revisits_; }
  // The scale on the match's odometry prior for the next update (RbpfOptions::adaptivePrior;
  // 1 when off) and the running mean of the squared strong-axis offsets (σ²) behind it.
  double priorScale() const;
  double offsetVariance() const { return offsetVariance_; }
  // Tiles held by the particles' maps, counting each shared tile once.
  std::size_t distinctTiles() const;

 private:
  struct ScanRecord {
    double t = 0.0;
    Pose2 odometry;          // accumulated odometry at the scan
    std::size_t update = 0;  // the last filter update at or before the scan
    Pose2 sinceUpdate;       // motion from the pose at that update (its frame)
  };
  // A scan between updates whose refined motion (refineIntermediate) is still to come:
  // it is matched against the best particle's map from its pose at the last update, and
  // both stay as they are until the next update, which runs these matches in its parallel
  // loop beside the particles; a snapshot or the texture that needs them earlier runs
  // them at once (refinePending). Either way the same match on the same inputs.
  struct PendingScan {
    std::size_t scan = 0;               // index into scans_
    std::vector<Eigen::Vector2f> hits;  // body frame, metres
  };
  void scanStep(const Event& event, StepStats& stats);
  // The motion since the update of pending scan `p`, refined against `map` from `pose`
  // (the best particle's at the last update), or its odometry when too few endpoints match.
  Pose2 refinedMotion(const PendingScan& p, const TiledGrid& map, const Pose2& pose) const;
  // Runs the pending matches here and now (for snapshot() and the texture).
  void refinePending() const;
  // Whether the scan at time t triggers a filter update (the gate over distance, angle,
  // time since the last update, and the turn rate since the previous scan).
  bool updateDue(double t) const;
  void firstScan();
  void filterUpdate(std::size_t step, StepStats& stats);
  void resample(std::size_t step, StepStats& stats);
  // Whether the best particle's predicted scan, leaving what it just visited, runs into
  // map visited long ago (RbpfOptions::wideRevisitDistance; at most once per that
  // distance): every particle then runs the wide match.
  bool revisitDue(const Pose2& increment);
  // Pose of particle i now: its update pose ⊕ odometry since the update.
  Pose2 currentPose(std::size_t i) const;
  // World pose of scan `scan` (index into scans_) on the best particle's path.
  Pose2 scanPose(std::size_t scan) const;

  SlamOptions options_;
  RbpfOptions rbpf_;
  DatasetPtr dataset_;
  ParticleFilter<RbpfParticle> filter_;
  MotionGate gate_;
  PreparedScan scan_;
  // scans_' refined motions are filled in lazily (refinePending), also from const
  // accessors; pending_ lists the scans still to refine.
  mutable std::vector<ScanRecord> scans_;
  mutable std::vector<PendingScan> pending_;
  std::vector<Pose2> updateOdometry_;  // accumulated odometry at each filter update
  Pose2 odometry_;                     // accumulated odometry now
  double pathLength_ = 0.0;            // metres of odometry travelled (the maps' stamps)
  double lastRevisit_ = 0.0;           // pathLength_ at the last revisit trigger
  std::size_t revisits_ = 0;
  // Running mean of the squared strong-axis match offsets (RbpfOptions::adaptivePrior).
  double offsetVariance_ = 0.0;
  void updateOffsetVariance(const std::vector<double>& residuals);
  std::size_t steps_ = 0;
  StepStats last_;
  TextureFeed texture_;
  mutable std::weak_ptr<const GridImage> image_;                // while a snapshot holds it
  mutable std::pair<std::size_t, std::size_t> imageKey_{0, 0};  // (updates, best) of image_
};

}  // namespace pfslam
