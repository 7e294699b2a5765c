#pragma once
// The improved proposal of Grisetti, Stachniss, Burgard (IEEE T-RO 2007, §IV): for one
// particle with pose x_{t−1} (world) and the odometry increment u (frame of x_{t−1}),
//  1. x' = x_{t−1} ⊕ u; scan-match the scan against the particle's map from x'
//     (scan_refiner.h) → x̂;
//  2. evaluate τ(x_j) = p(z | m, x_j) · p(x_j | x_{t−1}, u) on a (2k+1)³ lattice of
//     poses x_j around x̂ (likelihood field × odometry Gaussian);
//  3. fit μ = Σ x_j τ_j / η, Σ = Σ (x_j − μ)(x_j − μ)ᵀ τ_j / η with η = Σ τ_j, draw
//     x_t ~ N(μ, Σ), and return log η for the weight update w_t = w_{t−1} · η (and μ,
//     which the path may report instead of x_t: RbpfOptions::pathAtMean);
//  1b. when the local match is poor (or at a revisit: the scan falls on map written long
//     ago, RbpfOptions::wideRevisitDistance) and RbpfOptions::wideMatch is on, a branch-and-bound
//     search over a wide window (observation/branch_bound_matcher.h) may replace x̂ and
//     re-centre the motion prior on it (the odometry increment taken as an outlier); at a
//     revisit with RbpfOptions::wideOldMap the search is scored on the old map only
//     (oldMapMatch: the loop closure);
//  3b. with RbpfOptions::hessianCovariance, Σ is instead the Laplace approximation
//     (H + Σ_odo⁻¹)⁻¹ of τ at x̂ (degeneracy awareness: wide along unconstrained axes);
//  1c. the match's odometry prior is matchPriorGain · priorScale times the odometry model's
//     (the engine's adaptive scale: RbpfOptions::adaptivePrior);
//  4. when the match fails (too few endpoints near occupied cells), draw x_t from the
//     odometry model instead and return log p(z | m, x_t) (the standard proposal).
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "filter/random_stream.h"
#include "geometry/pose2.h"
#include "observation/likelihood_field.h"
#include "slam/rbpf_options.h"

namespace pfslam {

struct ProposalResult {
  Pose2 pose;              // x_t, world
  Pose2 mean;              // the proposal's mean: μ, or the odometry prediction when unmatched
  double logEta = 0.0;     // log of the weight factor
  bool matched = false;    // the improved proposal was used
  bool recovered = false;  // the wide-window match replaced the local one (rbpf_options.h)
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of the fitted Gaussian (m, rad)
  // The local match's offset from the odometry prediction along the scan's best-constrained
  // xy direction (the largest eigenvector of the scan information's xy block at the match),
  // in odometry σ_xy: a sample of the odometry's own error where the scan pins the pose
  // (RbpfOptions::adaptivePrior). NaN when the local match failed or was replaced.
  double strongResidual = std::numeric_limits<double>::quiet_NaN();
};

// The revisit trigger's verdict for one filter update (rbpf_engine.h: revisitDue):
// whether the scan falls on old map, and the stamp (metres of odometry travelled) below
// which map counts as old (TiledGrid::setWriteStamp).
struct RevisitCue {
  bool due = false;
  double before = 0.0;  // m
};

// Standard deviations (σ_xy metres, σ_θ radians) of the odometry model for increment u.
Eigen::Vector2d odometrySigmas(const Pose2& increment, const RbpfOptions& options);

// The odometry prior of the proposal's local match and of the scans between updates
// (scan_refiner.h: odometryPrior): matchPriorGain · scale times the odometry model's,
// scale the engine's adaptive factor (RbpfOptions::adaptivePrior; 1 = off).
Eigen::Vector3d matchPrior(const Eigen::Vector2d& sigmas, const RbpfOptions& options, double scale);

ProposalResult improvedProposal(const LikelihoodField& field,
                                const std::vector<Eigen::Vector2f>& endpoints,
                                const Pose2& previous, const Pose2& increment,
                                const RbpfOptions& options, RandomStream& random,
                                const RevisitCue& revisit = {}, double priorScale = 1.0);

}  // namespace pfslam
