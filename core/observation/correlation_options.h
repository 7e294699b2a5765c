#pragma once
// Laser-grid correlation options (reports 000–004: the scan's endpoints, placed by a
// particle's pose, are compared with the map over a 9×9 cell neighbourhood and a few yaw
// offsets; the particle moves to the best one; weights by softmax of the scores).
#include "common/option_schema.h"
#include "observation/branch_bound_matcher.h"

namespace pfslam {

enum class CorrelationScore {
  Binary,   // Σ over endpoints of the binarised map (1 = occupied)
  LogOdds,  // Σ over endpoints of the cells' log-odds
  // Σ over endpoints of the smoothed binary map (2 occupied, 1 next to an occupied cell,
  // OccupancyGrid::smoothedAt): about twice the binary score's scale, so temperature
  // and penalties scale with it.
  SmoothedBinary,
};

struct CorrelationOptions {
  int windowHalfCells = 4;                        // k: a (2k+1)×(2k+1) cell neighbourhood (9×9)
  static constexpr int kMaxYawOffsets = 361;      // hard bound (one per degree and a half)
  static constexpr int kMaxWindowHalfCells = 24;  // cells: the map tiles' raster halo
  int yawOffsets = 5;  // number of yaw hypotheses, centred on the particle's heading
  double yawStep = 0.0087266462599716477;  // radians between yaw hypotheses (0.5°)
  CorrelationScore score = CorrelationScore::Binary;
  // Weights are multiplied by softmax(score / temperature) (score units).
  double temperature = 1.0;
  // Motion prior on the shift: the score of a hypothesis is reduced by
  // shiftPenalty · (dx² + dy²) (dx, dy in cells) + yawPenalty · dyaw² (dyaw in yaw steps),
  // so that along directions the scan does not constrain (corridors) particles are not
  // dragged across the window by noise in a flat correlation. 0 = no prior: the plain
  // maximum of the correlation.
  double shiftPenalty = 0.0;
  double yawPenalty = 0.0;
  // Sub-cell refinement of the best offset: a parabola fit of the (penalised) score
  // through the best cell and its neighbours in x, y and yaw moves the particle to the
  // fitted peak (up to ±½ cell, ±½ yaw step) instead of the lattice point. false = the
  // particle moves by whole cells and yaw steps to the best lattice point.
  bool subCellRefine = false;
  // Degeneracy awareness (observation/shift_degeneracy.h; Zhang, Kaess and Singh, ICRA
  // 2016): the Hessian of a quadratic fitted to the unpenalised scores of the best yaw's
  // window gives the curvature along its two eigen-directions; when the flatter one's is
  // below degeneracyRatio times the other's (a corridor's axis), the particle's shift
  // along it is dropped and it keeps its predicted position there. 0 = off.
  double degeneracyRatio = 0.0;
  // Wide-window recovery of the cloud (branch_bound_matcher.h): when, after the local
  // match, fewer than wideMatchBelow of the best particle's endpoints lie on or next to
  // an occupied cell, a branch-and-bound search over ±wide.linearWindow metres ×
  // ±wide.angularWindow radians around its pose looks for the scan; if its mean score
  // (occupancyScores(), in [0, 1]) reaches wideMinScore and it explains more endpoints,
  // every particle is moved rigidly with the best one onto the recovered pose (the
  // odometry since the last scan taken as an outlier). With degeneracyRatio, pf drops the
  // part of that move along a direction the local match at the recovered pose finds
  // unconstrained (withoutDegenerateMove, shift_degeneracy.h). false = the local window only.
  // Revisit trigger: the search also runs when at least wideRevisitFraction of the best
  // particle's endpoints within wideRevisitRange metres fall on map last visited (seen
  // within that range) more than wideRevisitDistance metres of odometry ago
  // (mapping/revisit_stamps.h; 0 = off).
  bool wideMatch = false;
  double wideMatchBelow = 0.5;
  double wideMinScore = 0.5;
  double wideRevisitDistance = 0.0;
  double wideRevisitFraction = 0.5;
  double wideRevisitRange = 4.0;
  // Loop closing at a revisit (branch_bound_matcher.h: oldMapMatch): the best particle's
  // endpoints on old map (blocks stamped more than wideRevisitDistance ago) are matched by
  // the wide search against the old map only, and its local pose on the same scores; the
  // cloud moves rigidly onto the wide pose when that mean score (occupancyScores(), in
  // [0, 1]) is higher by at least wideOldMapMargin than both the local pose's and that of
  // the best pose 0.5 m or more away (OldMapMatch::closes). false = scored on the whole map.
  bool wideOldMap = false;
  double wideOldMapMargin = 0.1;
  double wideOldMapWindow = 3.0;  // m, half-width of its translation window (wide.linearWindow
                                  // is the poor-match search's)
  WideMatchOptions wide;
};

// The schema rows (keys relative to the "correlation" object).
const OptionTable<CorrelationOptions>& correlationOptionTable();
nlohmann::json toJson(const CorrelationOptions& options);

}  // namespace pfslam
