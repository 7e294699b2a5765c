#pragma once
// Scan matching against a likelihood field, the first stage of the improved proposal of
// Grisetti, Stachniss, Burgard (IEEE T-RO 2007):
//  1. correlative search: every translation of a (2k+1)² lattice (step `searchStep`
//     metres, world axes) × every yaw of 2j+1 offsets (`searchYawStep` radians) around
//     the guess, scored by the likelihood field's log-likelihood; the best one wins
//     (ties: the first, i.e. the one nearest the guess);
//  2. sub-cell refinement: Gauss–Newton (Levenberg–Marquardt damped) on the residuals
//     r_i = d(T(ξ)·p_i), the bilinearly interpolated distance of each endpoint, over
//     ξ = (x, y, θ) (metres, radians; body → world).
// Both stages add an optional Gaussian prior around the guess, the odometry's: the cost is
// Σ r_i² + Σ_k prior_k · (ξ_k − guess_k)² (prior in metres² per unit², i.e. σ_endpoint² /
// σ_k²), so that along directions the scan does not constrain (a corridor's axis) the
// match stays at the guess instead of drifting with the noise of a flat cost.
// The match fails (ok = false) when fewer than minMatchedFraction of the endpoints lie
// within the field's truncation distance of an occupied cell.
#include <vector>

#include <Eigen/Core>

#include "geometry/pose2.h"
#include "observation/likelihood_field.h"

namespace pfslam {

struct ScanRefinerOptions {
  int searchHalfCells = 1;        // k: translations −k … k steps per axis
  double searchStep = 0.05;       // metres between translations
  int searchYawHalfSteps = 1;     // j: yaw offsets −j … j
  double searchYawStep = 0.0087;  // radians between yaw offsets (0.5°)
  int iterations = 10;            // Gauss–Newton iterations at most
  int beamStride = 1;             // use every n-th endpoint for matching
  double minMatchedFraction = 0.3;
};

struct RefinedMatch {
  Pose2 pose;
  bool ok = false;
  double matchedFraction = 0.0;  // endpoints within the truncation distance at `pose`
  double logLikelihood = 0.0;    // at `pose`, over the matched beam subset
};

RefinedMatch refineScan(const LikelihoodField& field, const std::vector<Eigen::Vector2f>& body,
                        const Pose2& guess, const ScanRefinerOptions& options,
                        const Eigen::Vector3d& prior = Eigen::Vector3d::Zero());

// Stage 2 alone: Gauss–Newton from `start` with the prior around `guess`; returns the
// refined pose.
Pose2 gaussNewtonRefine(const LikelihoodField& field, const std::vector<Eigen::Vector2f>& body,
                        const Pose2& start, int stride, int iterations, const Pose2& guess = {},
                        const Eigen::Vector3d& prior = Eigen::Vector3d::Zero());

// The information matrix of the scan at `pose`: Σ_i J_iᵀ J_i / σ² over every stride-th
// endpoint, J_i = ∂d(T(ξ)·p_i)/∂(x, y, θ) (the Gauss–Newton Hessian of the likelihood
// field's negative log-likelihood, σ the field's endpoint deviation). Along a direction
// the scan does not constrain (a featureless corridor's axis) it is ~0.
Eigen::Matrix3d scanInformation(const LikelihoodField& field,
                                const std::vector<Eigen::Vector2f>& body, const Pose2& pose,
                                int stride);

// The prior weights for odometry standard deviations σ_xy (m), σ_θ (rad) and an endpoint
// standard deviation σ (m): (σ²/σ_xy², σ²/σ_xy², σ²/σ_θ²).
Eigen::Vector3d odometryPrior(double sigmaXY, double sigmaTheta, double sigma);

}  // namespace pfslam
