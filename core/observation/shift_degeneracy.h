#pragma once
// Degeneracy awareness for the laser-grid correlation's shift (issue #12): along a
// featureless corridor the correlation is flat along the axis, and what slope it has
// there is an artefact — a scan shifted back overlaps more of the map that earlier scans
// built (its far endpoints leave the unmapped frontier) — so following the best shift
// along the axis drags the particle back a little at every scan (the pf lost 5 % of the
// path on sim long-corridor-2). The remedy is the solution remapping of Zhang, Kaess and
// Singh, "On degeneracy of optimization-based state estimation problems", ICRA 2016:
// the curvature (Hessian) of the score is estimated, and the update is kept only along
// its well-conditioned eigen-directions; along a degenerate one the particle keeps its
// predicted (odometry) position.
#include <optional>

#include <Eigen/Core>

#include "geometry/pose2.h"

namespace pfslam {

// Hessian of the least-squares quadratic s(x, y) ≈ c + gᵀd + ½ dᵀHd fitted to the
// (2k+1)² scores of a window, scores[(dy + k)·(2k+1) + (dx + k)] (d in cells; H in score
// units per cell²). k ≥ 1.
Eigen::Matrix2d scoreHessian(const double* scores, int k);

// The degenerate direction of the scores, if any: with κ₁ ≥ κ₂ the curvatures
// (−eigenvalues of H), when κ₁ > 0 and κ₂ < ratio · κ₁ the unit eigenvector of κ₂ (the
// direction along which the scan does not constrain the shift). ratio ≤ 0: none.
std::optional<Eigen::Vector2d> degenerateDirection(const Eigen::Matrix2d& hessian, double ratio);

// `v` less its component along the unit vector `flat`; no direction: `v`.
Eigen::Vector2d withoutComponent(const Eigen::Vector2d& v,
                                 const std::optional<Eigen::Vector2d>& flat);

// `shift` less its component along the degenerate direction, if there is one.
Eigen::Vector2d constrainedShift(const Eigen::Matrix2d& hessian, const Eigen::Vector2d& shift,
                                 double ratio);

// `to` with its move from `from` (metres, world axes) less the component along `flat`,
// the direction in which the scan does not constrain the position at `to`
// (MatchResult::degenerate of the local match there); the heading is `to`'s. pf's
// wide-window recovery (correlation.wideMatch) moves the cloud so: along a corridor's
// axis the wide search's best pose slides as far as its window for a few more
// explained endpoints (sim long-corridor-7: 0.6-1.0 m at ten scans in a row), the
// local shift's frontier drag writ large. No direction: `to`.
Pose2 withoutDegenerateMove(const Pose2& from, const Pose2& to,
                            const std::optional<Eigen::Vector2d>& flat);

}  // namespace pfslam
