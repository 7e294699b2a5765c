#pragma once
// Options of the "rbpf" engine: a Rao-Blackwellized particle filter with per-particle
// maps and the improved proposal (Grisetti, Stachniss, Burgard: "Improved techniques for
// grid mapping with Rao-Blackwellized particle filters", IEEE T-RO 2007; GMapping's
// parameter names are given in brackets). Read from the preset's "rbpf" object.
#include <cstddef>

#include "filter/filter_options.h"
#include "mapping/mapping_options.h"
#include "mapping/tiled_grid.h"
#include "motion/motion_options.h"
#include "observation/branch_bound_matcher.h"
#include "observation/scan_refiner.h"

namespace pfslam {

struct RbpfOptions {
  // The shared components, nested (one name per concept, DESIGN.md, Configuration):
  //  - filter: particles and the selective-resampling ratio (resample when
  //    N_eff = 1/Σw² < resampleRatio · N) [particles, resampleThreshold];
  //  - mapping: the per-particle maps (log-odds, tiled copy-on-write) [delta,
  //    occupancy thresholds], and the update gate: the filter updates once the odometry
  //    has travelled updateDistance metres or turned updateAngle radians since the last
  //    update [linearUpdate, angularUpdate]; the scans between are placed by odometry
  //    from the last update;
  //  - motion: the odometry noise, standard deviations growing linearly with the motion
  //    since the last update [srr, srt, str, stt]: σ_xy = alpha3·|Δt| + alpha4·|Δθ| +
  //    sigmaX (metres, both axes), σ_θ = alpha2·|Δt| + alpha1·|Δθ| + sigmaTheta (radians).
  FilterOptions filter{.particles = 30, .resampleRatio = 0.5};
  MappingOptions mapping{.resolution = 0.05,
                         .logOddsHit = 1.3862943611198906,
                         .logOddsMiss = 0.4,
                         .logOddsMin = -5.545177444479562,
                         .logOddsMax = 5.545177444479562,
                         .updateDistance = 0.5,
                         .updateAngle = 0.25};
  MotionOptions motion{.sigmaX = 0.01,
                       .sigmaTheta = 0.005,
                       .alpha1 = 0.2,
                       .alpha2 = 0.1,
                       .alpha3 = 0.1,
                       .alpha4 = 0.1};
  // Adaptive updates: also update once temporalUpdate seconds have passed since the last
  // update [temporalUpdate] (0 = off), and at every scan whose odometry turn rate since
  // the previous scan exceeds maxTurnRate radians per second (0 = off), so that during
  // fast turns, where odometry heading is least reliable, the scan corrects it at once
  // instead of after angularUpdate radians of unchecked odometry.
  double temporalUpdate = 0.0;
  double maxTurnRate = 0.0;
  // Scans between updates: refine their odometry pose against the best particle's map.
  bool refineIntermediate = true;

  double maxUrange = 20.0;  // metres: beams are hits up to this range, longer ones only clear

  // Likelihood field: endpoint standard deviation (metres) [sigma] and the distance
  // transform's truncation (metres).
  double sigma = 0.05;
  double maxDistance = 0.15;

  ScanRefinerOptions match;  // correlative search + Gauss–Newton [kernelSize, lstep, astep]
  // Weight of the odometry prior in scan matching (scan_refiner.h), 1 = the odometry
  // model below against independent endpoints of standard deviation sigma; 0 = none.
  double matchPriorGain = 1.0;
  // Adaptive odometry prior: the match's prior is scaled by s = clamp(adaptivePriorReference
  // / v, 1, adaptivePriorMax), v an exponential average (weight adaptivePriorRate per update)
  // of the particles' mean squared offset of the local match from the odometry prediction
  // along the scan's best-constrained direction, in odometry σ (ProposalResult::
  // strongResidual). Where the scan pins the pose, that offset is the odometry's own error:
  // when odometry proves better than its model, the match trusts it more along the
  // directions the scan leaves open (a corridor's axis), instead of taking the scan's
  // along-axis jitter; when odometry is as bad as modelled or worse, s = 1. false = s = 1.
  bool adaptivePrior = false;
  double adaptivePriorReference = 0.04;  // v (σ², dimensionless) at which s = 1
  double adaptivePriorMax = 2.0;
  double adaptivePriorRate = 0.05;
  // Wide-window recovery (observation/branch_bound_matcher.h): when the local match leaves
  // fewer than wideMatchBelow of the endpoints near occupied cells, a branch-and-bound
  // search over ±wide.linearWindow metres × ±wide.angularWindow radians around the
  // odometry prediction looks for the scan; if its mean likelihood score (exp(−d²/2σ²),
  // in [0, 1]) reaches wideMinScore and the refined match explains more endpoints than the
  // local one, the odometry increment is taken as an outlier: the match and the proposal's
  // motion prior are centred on the recovered pose. false = the local match only.
  bool wideMatch = false;
  double wideMatchBelow = 0.5;
  double wideMinScore = 0.5;
  WideMatchOptions wide;
  // Plausibility of that recovery under the motion model: a recovered pose whose offset
  // from the odometry prediction, in the prediction's frame and in units of the odometry
  // model's standard deviations for this increment (odometrySigmas: σ_xy on x and y, σ_θ
  // on yaw), has a Mahalanobis norm above wideMaxSigmas is taken only when it explains
  // more than wideFarFraction of the endpoints (1 = never). A heading that a fast turn's odometry
  // got 10–20° wrong is a few σ_θ off; a 1 m jump after 0.5 m of travel (σ_xy ≈ 6 cm) is ~16 σ:
  // right when the end of a long corridor corrects the drift along it (the scan then fits almost
  // entirely), wrong when it lands on a door frame or a pillar one period along a corridor that
  // fits a little better than the true pose. A revisit's wide match (below, without wideOldMap) is
  // not bounded: a loop closure moves the pose by all the drift since. wideMaxSigmas 0 = no bound.
  double wideMaxSigmas = 0.0;
  double wideFarFraction = 1.0;
  // Revisit trigger of the wide match: it also runs when at least wideRevisitFraction of
  // the endpoints within wideRevisitRange metres fall on map tiles the particle last
  // visited (saw within that range) more than wideRevisitDistance metres of odometry ago
  // — the robot is back in a place it mapped long before, where the drift accumulated
  // since shows as an offset against the old map (a loop closure that the local window
  // may not reach). 0 = off.
  double wideRevisitDistance = 0.0;
  double wideRevisitFraction = 0.5;
  double wideRevisitRange = 4.0;
  // Loop closing at a revisit (observation/branch_bound_matcher.h: oldMapMatch): the
  // endpoints that fall on old map at the local match's pose — tiles last visited more
  // than wideRevisitDistance metres of odometry ago — are matched by the wide search
  // against the old map only, and the local pose is scored on the same old-map scores;
  // the wide pose (refined with those endpoints) replaces the local match when its mean
  // old-map score (exp(−d²/2σ²) per endpoint, in [0, 1]) is higher by at least
  // wideOldMapMargin (0: any gain; 1: never) than both the local match's and that of the
  // best pose 0.5 m or more from it (OldMapMatch::closes: the place must be unique in the
  // window, not one point of a corridor or one of two twin rooms). Without it the map written since
  // the robot left the place, drifted with it, explains the scan best near the drifted pose and the
  // loop is not closed. false = the revisit's wide match is scored on the whole map and
  // accepted as above.
  bool wideOldMap = false;
  double wideOldMapMargin = 0.1;
  double wideOldMapWindow = 3.0;  // m, half-width of its translation window (wide.linearWindow
                                  // is the poor-match search's)

  // Improved proposal: poses sampled on a (2k+1)³ lattice around the match, steps in
  // metres and radians [llsamplerange/llsamplestep, lasamplerange/lasamplestep]; the
  // fitted Gaussian's standard deviations are at least minSigmaXY / minSigmaTheta.
  int sampleHalfSteps = 1;
  double sampleStepXY = 0.01;
  double sampleStepTheta = 0.005;
  double minSigmaXY = 0.002;
  double minSigmaTheta = 0.001;
  // Degeneracy awareness: the drawn pose's covariance is the Laplace approximation of
  // τ at the match, (H + Σ_odo⁻¹)⁻¹, H the scan's information matrix
  // (scan_refiner.h: scanInformation) and Σ_odo the odometry model's covariance, instead
  // of the lattice's weighted spread; along a featureless corridor H is ~0 there and the
  // particles spread along it as far as the odometry allows, while across it they stay
  // tight. false = the lattice covariance (GMapping).
  bool hessianCovariance = false;
  // The path (the trajectory the run reports) records the fitted Gaussian's mean μ at each
  // update instead of the drawn pose x_t ~ N(μ, Σ); the particle's pose, its map and its
  // weight still follow the draw, so the filter is unchanged. μ is the proposal's estimate
  // of x_t given the particle's map and its pose at the previous update; the draw adds its
  // sampling noise (of order √Σ, ~1 cm per axis) to every update of the reported path, which
  // shows in the relations between nearby times. false = the path is the drawn poses
  // (GMapping, Grisetti et al. 2007).
  bool pathAtMean = false;

  // Log weights grow by weightGain · log η (η: the proposal's normaliser), a smoothing of
  // the likelihood so that weights do not collapse on one particle [1/(ogain·N)].
  double weightGain = 0.01;

  TiledGridParams gridParams() const;
};

// The schema rows (keys relative to the "rbpf" object).
const OptionTable<RbpfOptions>& rbpfOptionTable();
nlohmann::json toJson(const RbpfOptions& options);

}  // namespace pfslam
