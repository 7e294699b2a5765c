#include "slam/rbpf_engine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "common/elapsed_ms.h"
#include "common/parallel_for.h"
#include "filter/random_stream.h"
#include "geometry/angle.h"
#include "motion/motion_model.h"
#include "slam/rbpf_proposal.h"

namespace pfslam {
namespace {

using Clock = std::chrono::steady_clock;

template <class Body>
void forEachParticle(std::size_t n, Body&& body) {
  parallelFor(0, n, 1, std::forward<Body>(body));
}

// The wall time (ms) of the per-particle tasks as update and map time, in proportion to
// the tasks' summed proposal and mapping times.
void splitElapsed(double wallMs, const std::vector<double>& proposalMs,
                  const std::vector<double>& mapMs, StepStats& stats) {
  double proposal = 0.0, map = 0.0;
  for (std::size_t i = 0; i < proposalMs.size(); ++i) {
    proposal += proposalMs[i];
    map += mapMs[i];
  }
  const double total = proposal + map;
  stats.updateMs = total > 0.0 ? wallMs * proposal / total : wallMs;
  stats.mapMs = wallMs - stats.updateMs;
}

MotionGateThresholds gateOf(const RbpfOptions& o) {
  return {.distance = o.mapping.updateDistance,
          .angle = o.mapping.updateAngle,
          .period = o.temporalUpdate,
          .maxTurnRate = o.maxTurnRate};
}

}  // namespace

RbpfEngine::RbpfEngine(const SlamOptions& options)
    : options_(options),
      rbpf_(options.rbpf),
      filter_(options.rbpf.filter, options.seed),
      gate_(gateOf(options.rbpf)) {}

RbpfEngine::~RbpfEngine() = default;

void RbpfEngine::reset(DatasetPtr dataset) {
  dataset_ = std::move(dataset);
  filter_.reset(RbpfParticle{Pose2{}, TiledGrid(rbpf_.gridParams()), nullptr});
  gate_.reset();
  scan_.clear();
  scans_.clear();
  pending_.clear();
  updateOdometry_.clear();
  odometry_ = Pose2{};
  pathLength_ = lastRevisit_ = 0.0;
  offsetVariance_ = rbpf_.adaptivePriorReference;
  revisits_ = 0;
  steps_ = 0;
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
    gate_.addIncrement(u);
    pathLength_ += std::hypot(u.x, u.y);
    stats.predictMs = elapsedMs(start);
  } else if (event.kind == EventKind::Scan) {
    scanStep(event, stats);
    if (texture_.pending()) refinePending();
    if (texture_.pending() && scans_.size() >= 2)
      stats.textureMs = texture_.flush({scans_[scans_.size() - 2].t, scanPose(scans_.size() - 2)},
                                       {scans_.back().t, scanPose(scans_.size() - 1)});
  } else {
    stats.textureMs = texture_.onImage(event, !scans_.empty(), currentPose(bestIndex()));
  }
  ++steps_;
  // N_eff as the update left it (resample() recorded it before resetting the weights).
  if (!stats.resampled) stats.neff = filter_.effectiveSampleSize();
  stats.bestPose = currentPose(bestIndex());
  last_ = stats;
  return stats;
}

Pose2 RbpfEngine::currentPose(std::size_t i) const {
  const Pose2& pose = filter_.states()[i].pose;
  if (updateOdometry_.empty()) return pose;
  return pose * Pose2::between(updateOdometry_.back(), odometry_);
}

Pose2 RbpfEngine::scanPose(std::size_t scan) const {
  // As snapshot() places every scan: the best path's pose at its update ⊕ the motion since.
  const ScanRecord& r = scans_.at(scan);
  const PathNode* n = filter_.best().path.get();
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
  if (stats.updated) gate_.restart(event.t);
  // Scans before the first mapped one are placed by odometry from the origin.
  const std::size_t update = updateOdometry_.empty() ? 0 : updateOdometry_.size() - 1;
  Pose2 since;  // the odometry since the update; refined later when refineIntermediate
  if (!stats.updated && !updateOdometry_.empty()) {
    since = Pose2::between(updateOdometry_.back(), odometry_);
    if (rbpf_.refineIntermediate && !scan_.hits.empty())
      pending_.push_back({scans_.size(), scan_.hits});
  }
  scans_.push_back({event.t, odometry_, update, since});
}

Pose2 RbpfEngine::refinedMotion(const PendingScan& p, const TiledGrid& map,
                                const Pose2& pose) const {
  const Pose2 odometry = scans_[p.scan].sinceUpdate;
  const LikelihoodField field(map, rbpf_.sigma);
  const Pose2 guess = pose * odometry;
  const Eigen::Vector2d sigmas = odometrySigmas(odometry, rbpf_);
  const Pose2 refined =
      gaussNewtonRefine(field, p.hits, guess, rbpf_.match.beamStride, rbpf_.match.iterations, guess,
                        matchPrior(sigmas, rbpf_, priorScale()));
  int matched = 0;
  field.logLikelihood(p.hits, refined, rbpf_.match.beamStride, &matched);
  const double used = std::ceil(p.hits.size() / double(rbpf_.match.beamStride));
  if (matched < rbpf_.match.minMatchedFraction * used) return odometry;
  return Pose2::between(pose, refined);
}

void RbpfEngine::refinePending() const {
  const RbpfParticle& best = filter_.best();
  for (const PendingScan& p : pending_)
    scans_[p.scan].sinceUpdate = refinedMotion(p, best.map, best.path->pose);
  pending_.clear();
}

bool RbpfEngine::updateDue(double t) const {
  double turnRate = 0.0;  // rad/s since the previous scan
  if (!scans_.empty()) {
    const ScanRecord& previous = scans_.back();
    const double dt = t - previous.t;
    const double turn = std::abs(wrapAngle(odometry_.theta - previous.odometry.theta));
    if (dt > 0.0) turnRate = turn / dt;
  }
  return gate_.due(t, turnRate);
}

void RbpfEngine::firstScan() {
  // One map for everybody: all particles share its tiles from the start.
  std::vector<RbpfParticle>& particles = filter_.states();
  RbpfParticle& first = particles[0];
  first.map.setWriteStamp(pathLength_, rbpf_.wideRevisitRange);
  first.map.integrate(scan_.origin, scan_.hits, scan_.clearRays, first.pose, rbpf_.maxUrange);
  first.path = std::make_shared<const PathNode>(first.pose, 0, nullptr);
  for (std::size_t i = 1; i < particles.size(); ++i) particles[i] = first;
  updateOdometry_.push_back(odometry_);
}

void RbpfEngine::filterUpdate(std::size_t step, StepStats& stats) {
  const Pose2 increment = Pose2::between(updateOdometry_.back(), odometry_);
  const std::size_t update = updateOdometry_.size();
  std::vector<RbpfParticle>& particles = filter_.states();
  const auto start = Clock::now();
  const RevisitCue revisit{revisitDue(increment), pathLength_ - rbpf_.wideRevisitDistance};
  // One task per particle: its proposal (which reads only its own map) and then the scan's
  // integration into that map, so that the two cores share both halves and meet once per
  // update. Shared tiles are cloned before a write (TiledGrid), never changed under a
  // reader.
  // The scans since the last update are refined as tasks of the same loop, against a
  // copy of the best particle's map as it is now (the copy shares its tiles; the
  // particle's writes clone them).
  const TiledGrid bestMap = pending_.empty() ? TiledGrid() : filter_.best().map;
  // The refinement starts from the best path's pose at the last update (the drawn pose, or
  // the proposal's mean with pathAtMean), so that the scans follow the reported path.
  const Pose2 bestPathPose = pending_.empty() ? Pose2() : filter_.best().path->pose;
  const std::size_t n = particles.size();
  std::vector<double> proposalMs(n + pending_.size()), mapMs(n + pending_.size());
  const double scale = priorScale();
  std::vector<double> residuals(n, std::numeric_limits<double>::quiet_NaN());
  forEachParticle(n + pending_.size(), [&](std::size_t i) {
    const auto taskStart = Clock::now();
    if (i >= n) {
      const PendingScan& q = pending_[i - n];
      scans_[q.scan].sinceUpdate = refinedMotion(q, bestMap, bestPathPose);
      proposalMs[i] = elapsedMs(taskStart);
      return;
    }
    RbpfParticle& p = particles[i];
    RandomStream random(options_.seed, step, i);
    const ProposalResult r = improvedProposal(LikelihoodField(p.map, rbpf_.sigma), scan_.hits,
                                              p.pose, increment, rbpf_, random, revisit, scale);
    residuals[i] = r.strongResidual;
    p.pose = r.pose;
    filter_.weigh(i, rbpf_.weightGain * r.logEta);
    const auto mapStart = Clock::now();
    proposalMs[i] = std::chrono::duration<double, std::milli>(mapStart - taskStart).count();
    p.map.setWriteStamp(pathLength_, rbpf_.wideRevisitRange);
    p.map.integrate(scan_.origin, scan_.hits, scan_.clearRays, p.pose, rbpf_.maxUrange);
    p.path = std::make_shared<const PathNode>(rbpf_.pathAtMean ? r.mean : p.pose, update,
                                              std::move(p.path));
    mapMs[i] = elapsedMs(mapStart);
  });
  splitElapsed(elapsedMs(start), proposalMs, mapMs, stats);
  pending_.clear();
  updateOffsetVariance(residuals);
  if (rbpf_.adaptivePrior) {
    stats.priorScale = scale;
    stats.offsetVariance = offsetVariance_;
  }
  filter_.normalise();
  updateOdometry_.push_back(odometry_);
  resample(step, stats);
}

double RbpfEngine::priorScale() const {
  if (!rbpf_.adaptivePrior) return 1.0;
  return std::clamp(rbpf_.adaptivePriorReference / offsetVariance_, 1.0, rbpf_.adaptivePriorMax);
}

void RbpfEngine::updateOffsetVariance(const std::vector<double>& residuals) {
  double sum = 0.0;
  int count = 0;
  for (const double r : residuals) {
    if (std::isnan(r)) continue;
    sum += r * r;
    ++count;
  }
  if (count == 0) return;
  const double a = rbpf_.adaptivePriorRate;
  offsetVariance_ = (1.0 - a) * offsetVariance_ + a * (sum / count);
}

bool RbpfEngine::revisitDue(const Pose2& increment) {
  const double d = rbpf_.wideRevisitDistance;
  if (!rbpf_.wideMatch || d <= 0.0 || pathLength_ - lastRevisit_ < d) return false;
  const RbpfParticle& best = filter_.best();
  const RevisitCounts n =
      best.map.revisitCounts(scan_.hits, best.pose * increment, rbpf_.match.beamStride,
                             pathLength_ - d, rbpf_.wideRevisitRange);
  if (!n.revisit(rbpf_.wideRevisitFraction)) return false;
  lastRevisit_ = pathLength_;
  ++revisits_;
  return true;
}

void RbpfEngine::resample(std::size_t step, StepStats& stats) {
  // Copies of a particle share its map's tiles and its path (copy-on-write).
  const auto start = Clock::now();
  const ResampleOutcome outcome = filter_.resampleIfDue(step);
  stats.neff = outcome.neff;
  stats.resampled = outcome.resampled;
  stats.resampleMs = elapsedMs(start);
}

std::size_t RbpfEngine::distinctTiles() const {
  std::unordered_set<const void*> tiles;
  for (const auto& p : filter_.states())
    p.map.forEachTile([&](const TiledGrid::Tile* t) { tiles.insert(t); });
  return tiles.size();
}

SnapshotPtr RbpfEngine::snapshot() const {
  refinePending();
  auto s = std::make_shared<Snapshot>();
  s->engine = name();
  s->step = steps_;
  s->t = last_.t;
  s->last = last_;
  s->bestPose = currentPose(bestIndex());
  for (std::size_t i = 0; i < filter_.size(); ++i) s->particles.push_back(currentPose(i));
  s->weights = filter_.weights();
  // Every scan: the best path's pose at its update ⊕ the odometry since that update.
  const RbpfParticle& best = filter_.best();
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
  const std::pair<std::size_t, std::size_t> key{updateOdometry_.size(), bestIndex()};
  std::shared_ptr<const GridImage> image = image_.lock();
  if (!image || imageKey_ != key) {
    image = std::make_shared<const GridImage>(
        best.map.toImage(rbpf_.mapping.occupiedThreshold, rbpf_.mapping.freeThreshold));
    image_ = image;
    imageKey_ = key;
  }
  s->grid = std::move(image);
  s->texture = texture_.image();
  const double c = std::cos(s->bestPose.theta), sn = std::sin(s->bestPose.theta);
  for (const auto& p : scan_.hits) {
    s->scanWorld.emplace_back(static_cast<float>(s->bestPose.x + c * p.x() - sn * p.y()),
                              static_cast<float>(s->bestPose.y + sn * p.x() + c * p.y()));
  }
  return s;
}

}  // namespace pfslam
