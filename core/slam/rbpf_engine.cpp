#include "slam/rbpf_engine.h"

#include <chrono>
#include <cmath>
#include <unordered_set>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "filter/particle_set.h"
#include "filter/random_stream.h"
#include "filter/resampler.h"
#include "geometry/angle.h"
#include "motion/motion_model.h"
#include "slam/rbpf_proposal.h"

namespace pfslam {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

template <class Body>
void forEachParticle(std::size_t n, Body&& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
                    });
}

}  // namespace

RbpfEngine::RbpfEngine(const SlamOptions& options) : options_(options), rbpf_(options.rbpf) {}

RbpfEngine::~RbpfEngine() = default;

void RbpfEngine::reset(DatasetPtr dataset) {
  dataset_ = std::move(dataset);
  particles_.assign(rbpf_.filter.particles,
                    RbpfParticle{Pose2{}, 0.0, TiledGrid(rbpf_.gridParams()), nullptr});
  scan_.clear();
  scans_.clear();
  updateOdometry_.clear();
  odometry_ = Pose2{};
  travelled_ = turned_ = 0.0;
  lastUpdateT_ = 0.0;
  steps_ = 0;
  best_ = 0;
  last_ = StepStats{};
  image_.reset();
  texture_.reset(options_.texture, rbpf_.mapping.resolution, dataset_);
}

StepStats RbpfEngine::step(const Event& event) {
  StepStats stats;
  stats.step = steps_;
  stats.t = event.t;
  if (event.kind == EventKind::Motion) {
    const auto start = Clock::now();
    const Pose2 u = motionIncrement(event.motion);
    odometry_ = odometry_ * u;
    travelled_ += std::hypot(u.x, u.y);
    turned_ += std::abs(u.theta);
    stats.predictMs = msSince(start);
  } else if (event.kind == EventKind::Scan) {
    scanStep(event, stats);
    if (texture_.pending() && scans_.size() >= 2)
      stats.textureMs = texture_.flush({scans_[scans_.size() - 2].t, scanPose(scans_.size() - 2)},
                                       {scans_.back().t, scanPose(scans_.size() - 1)});
  } else {
    stats.textureMs = texture_.onImage(event, !scans_.empty(), currentPose(best_));
  }
  ++steps_;
  // N_eff as the update left it (resample() recorded it before resetting the weights).
  if (!stats.resampled) stats.neff = effectiveSampleSize(normalisedWeights());
  stats.bestPose = currentPose(best_);
  last_ = stats;
  return stats;
}

std::vector<double> RbpfEngine::normalisedWeights() const {
  double maxLog = -1e300, sum = 0.0;
  for (const auto& p : particles_) maxLog = std::max(maxLog, p.logWeight);
  std::vector<double> w;
  w.reserve(particles_.size());
  for (const auto& p : particles_) sum += w.emplace_back(std::exp(p.logWeight - maxLog));
  for (double& x : w) x /= sum;
  return w;
}

Pose2 RbpfEngine::currentPose(std::size_t i) const {
  if (updateOdometry_.empty()) return particles_[i].pose;
  return particles_[i].pose * Pose2::between(updateOdometry_.back(), odometry_);
}

Pose2 RbpfEngine::scanPose(std::size_t scan) const {
  // As snapshot() places every scan: the best path's pose at its update ⊕ the motion since.
  const ScanRecord& r = scans_.at(scan);
  const PathNode* n = particles_[best_].path.get();
  while (n && n->update > r.update) n = n->parent.get();
  return n ? n->pose * r.sinceUpdate : r.odometry;
}

void RbpfEngine::scanStep(const Event& event, StepStats& stats) {
  if (!dataset_) return;
  prepareScan(dataset_->scans.at(event.index), dataset_->robot, options_.scan, scan_);
  if (updateOdometry_.empty()) {
    if (!scan_.hits.empty()) {
      firstScan();
      stats.updated = true;
    }
  } else if (!scan_.hits.empty() && updateDue(event.t)) {
    filterUpdate(stats.step, stats);
    stats.updated = true;
  }
  if (stats.updated) lastUpdateT_ = event.t;
  // Scans before the first mapped one are placed by odometry from the origin.
  const std::size_t update = updateOdometry_.empty() ? 0 : updateOdometry_.size() - 1;
  const auto start = Clock::now();
  const Pose2 since = stats.updated ? Pose2{} : motionSinceUpdate();
  if (!stats.updated) stats.updateMs = msSince(start);  // the intermediate refinement
  scans_.push_back({event.t, odometry_, update, since});
}

bool RbpfEngine::updateDue(double t) const {
  if (travelled_ >= rbpf_.mapping.updateDistance || turned_ >= rbpf_.mapping.updateAngle)
    return true;
  if (rbpf_.temporalUpdate > 0.0 && t - lastUpdateT_ >= rbpf_.temporalUpdate) return true;
  if (rbpf_.maxTurnRate > 0.0 && !scans_.empty()) {
    const ScanRecord& previous = scans_.back();
    const double dt = t - previous.t;
    const double turn = std::abs(wrapAngle(odometry_.theta - previous.odometry.theta));
    if (dt > 0.0 && turn > rbpf_.maxTurnRate * dt) return true;
  }
  return false;
}

Pose2 RbpfEngine::motionSinceUpdate() const {
  if (updateOdometry_.empty()) return Pose2{};
  const Pose2 odometry = Pose2::between(updateOdometry_.back(), odometry_);
  if (!rbpf_.refineIntermediate || scan_.hits.empty()) return odometry;
  const RbpfParticle& best = particles_[best_];
  const LikelihoodField field(best.map, rbpf_.sigma);
  const Pose2 guess = best.pose * odometry;
  const Eigen::Vector2d sigmas = odometrySigmas(odometry, rbpf_);
  const Eigen::Vector3d prior =
      rbpf_.matchPriorGain * odometryPrior(sigmas.x(), sigmas.y(), rbpf_.sigma);
  const Pose2 refined = gaussNewtonRefine(field, scan_.hits, guess, rbpf_.match.beamStride,
                                          rbpf_.match.iterations, guess, prior);
  int matched = 0;
  field.logLikelihood(scan_.hits, refined, rbpf_.match.beamStride, &matched);
  const double used = std::ceil(scan_.hits.size() / double(rbpf_.match.beamStride));
  if (matched < rbpf_.match.minMatchedFraction * used) return odometry;
  return Pose2::between(best.pose, refined);
}

void RbpfEngine::firstScan() {
  // One map for everybody: all particles share its tiles from the start.
  RbpfParticle& first = particles_[0];
  first.map.integrate(scan_.origin, scan_.hits, scan_.clearRays, first.pose, rbpf_.maxUrange);
  first.path = std::make_shared<const PathNode>(first.pose, 0, nullptr);
  for (std::size_t i = 1; i < particles_.size(); ++i) particles_[i] = first;
  updateOdometry_.push_back(odometry_);
  travelled_ = turned_ = 0.0;
}

void RbpfEngine::filterUpdate(std::size_t step, StepStats& stats) {
  const Pose2 increment = Pose2::between(updateOdometry_.back(), odometry_);
  const std::size_t update = updateOdometry_.size();
  std::vector<char> matched(particles_.size(), 0);
  const auto start = Clock::now();
  forEachParticle(particles_.size(), [&](std::size_t i) {
    RbpfParticle& p = particles_[i];
    RandomStream random(options_.seed, step, i);
    const LikelihoodField field(p.map, rbpf_.sigma);
    const ProposalResult r = improvedProposal(field, scan_.hits, p.pose, increment, rbpf_, random);
    p.pose = r.pose;
    p.logWeight += rbpf_.weightGain * r.logEta;
    matched[i] = r.matched ? 1 : 0;
  });
  stats.updateMs = msSince(start);
  const auto mapStart = Clock::now();
  forEachParticle(particles_.size(), [&](std::size_t i) {
    RbpfParticle& p = particles_[i];
    p.map.integrate(scan_.origin, scan_.hits, scan_.clearRays, p.pose, rbpf_.maxUrange);
    p.path = std::make_shared<const PathNode>(p.pose, update, std::move(p.path));
  });
  stats.mapMs = msSince(mapStart);
  // Normalise the log weights (log-sum-exp) and pick the best particle.
  double maxLog = -1e300;
  for (const auto& p : particles_) maxLog = std::max(maxLog, p.logWeight);
  double sum = 0.0;
  for (const auto& p : particles_) sum += std::exp(p.logWeight - maxLog);
  const double logSum = maxLog + std::log(sum);
  best_ = 0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    particles_[i].logWeight -= logSum;
    if (particles_[i].logWeight > particles_[best_].logWeight) best_ = i;
  }
  updateOdometry_.push_back(odometry_);
  travelled_ = turned_ = 0.0;
  resample(step, stats);
}

void RbpfEngine::resample(std::size_t step, StepStats& stats) {
  const auto start = Clock::now();
  const std::vector<double> weights = normalisedWeights();
  stats.neff = effectiveSampleSize(weights);
  if (stats.neff < rbpf_.filter.resampleRatio * static_cast<double>(particles_.size())) {
    RandomStream random(options_.seed, step, particles_.size());
    std::vector<std::size_t> drawn;
    resampleIndices(weights, particles_.size(), ResampleMethod::Stratified, random, drawn);
    std::vector<RbpfParticle> next;
    next.reserve(drawn.size());
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      next.push_back(particles_[drawn[k]]);  // copies share the map's tiles and the path
      next.back().logWeight = 0.0;
    }
    // The best particle's first copy stays "best" so the trajectory stays continuous.
    std::size_t newBest = 0;
    for (std::size_t k = 0; k < drawn.size(); ++k) {
      if (drawn[k] == best_) {
        newBest = k;
        break;
      }
    }
    particles_ = std::move(next);
    best_ = newBest;
    stats.resampled = true;
  }
  stats.resampleMs = msSince(start);
}

std::size_t RbpfEngine::distinctTiles() const {
  std::unordered_set<const void*> tiles;
  for (const auto& p : particles_)
    p.map.forEachTile([&](const TiledGrid::Tile* t) { tiles.insert(t); });
  return tiles.size();
}

SnapshotPtr RbpfEngine::snapshot() const {
  auto s = std::make_shared<Snapshot>();
  s->engine = name();
  s->step = steps_;
  s->t = last_.t;
  s->last = last_;
  s->bestPose = currentPose(best_);
  for (std::size_t i = 0; i < particles_.size(); ++i) s->particles.push_back(currentPose(i));
  s->weights = normalisedWeights();
  // Every scan: the best path's pose at its update ⊕ the odometry since that update.
  const RbpfParticle& best = particles_[best_];
  const std::vector<Pose2> path = pathPoses(best.path);
  s->trajectory.reserve(scans_.size());
  for (const ScanRecord& r : scans_) {
    if (path.empty()) {
      s->trajectory.push_back({r.t, r.odometry});
      continue;
    }
    s->trajectory.push_back({r.t, path[r.update] * r.sinceUpdate});
  }
  s->scansProcessed = scans_.size();
  const std::pair<std::size_t, std::size_t> key{updateOdometry_.size(), best_};
  if (!image_ || imageKey_ != key) {
    image_ = std::make_shared<const GridImage>(
        best.map.toImage(rbpf_.mapping.occupiedThreshold, rbpf_.mapping.freeThreshold));
    imageKey_ = key;
  }
  s->grid = image_;
  s->texture = texture_.image();
  const double c = std::cos(s->bestPose.theta), sn = std::sin(s->bestPose.theta);
  for (const auto& p : scan_.hits) {
    s->scanWorld.emplace_back(static_cast<float>(s->bestPose.x + c * p.x() - sn * p.y()),
                              static_cast<float>(s->bestPose.y + sn * p.x() + c * p.y()));
  }
  return s;
}

}  // namespace pfslam
