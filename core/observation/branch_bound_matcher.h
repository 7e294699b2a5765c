#pragma once
// Wide-window correlative scan matching by branch and bound over a max-pyramid (Olson,
// "Real-time correlative scan matching", ICRA 2009; Hess, Kohler, Rapp, Andor,
// "Real-time loop closure in 2D LIDAR SLAM", ICRA 2016, §V).
//
// The search space is the lattice of poses (x₀ + dx·r, y₀ + dy·r, θ₀ + j·δθ) around a
// guess (x₀, y₀, θ₀), r the map's cell size, |dx|, |dy| ≤ w = ⌈linearWindow / r⌉ and
// |j| ≤ ⌈angularWindow / δθ⌉; δθ defaults to Hess's acos(1 − r²/(2·d²)), d the farthest
// endpoint, so that no endpoint moves more than one cell between yaw steps. The score of
// a pose is Σ over endpoints of the raster's value in the endpoint's cell (endpoint cells
// computed once per yaw, translations are whole-cell shifts of them). Branch and bound:
// a node of height h stands for the 2^h × 2^h translations starting at its offset; its
// bound is the sum of pyramid level h under the shifted endpoints, ≥ every leaf's score
// below it. Nodes are expanded depth first, best bound first, and pruned when their bound
// cannot beat the best leaf found; the result is the exact maximum over the lattice (ties
// between equal scores: the first found).
//
// Frames: endpoints in the body frame (metres), poses body → world.
#include <algorithm>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose2.h"
#include "mapping/revisit_stamps.h"
#include "observation/score_pyramid.h"

namespace pfslam {

struct WideMatchOptions {
  double linearWindow = 1.0;      // metres, half-width of the translation window
  double angularWindow = 0.5236;  // radians, half-width of the yaw window (30°)
  double angularStep = 0.0;       // radians between yaws; 0 = Hess's rule above
  int beamStride = 1;             // use every n-th endpoint
};

struct WideMatchResult {
  Pose2 pose;              // the best lattice pose
  double score = 0.0;      // its score, Σ raster values
  double meanScore = 0.0;  // score / endpoints used, in [0, 1]
  long nodesScored = 0;    // bounds and leaves evaluated (for benchmarks)
};

// The lattice of one search: yaws and each yaw's endpoint cells (world cells at the
// guess translation) and the translation window.
struct WideMatchLattice {
  int window = 0;                                   // w, cells
  std::vector<double> yaws;                         // absolute headings θ₀ + j·δθ (radians)
  std::vector<std::vector<Eigen::Vector2i>> cells;  // per yaw: endpoint cells
  Eigen::Vector2i minCell{0, 0}, maxCell{0, 0};     // bounding box of all cells
  double resolution = 0.05;
};

WideMatchLattice wideMatchLattice(const std::vector<Eigen::Vector2f>& body, const Pose2& guess,
                                  double resolution, const WideMatchOptions& options);

// Pyramid levels needed so that one root node covers the window: ⌈log2(2w + 1)⌉ + 1.
int wideMatchLevels(const WideMatchLattice& lattice);

// The raster cells the search reads: [minCell − w, maxCell + w] (the origin of every
// block the bounds read lies in it).
void wideMatchRegion(const WideMatchLattice& lattice, int& cx0, int& cy0, int& width, int& height);

// The exact lattice maximum by branch and bound over `pyramid` (built over at least
// wideMatchRegion(), with at least wideMatchLevels() levels).
WideMatchResult branchAndBoundMatch(const MaxPyramid& pyramid, const WideMatchLattice& lattice,
                                    const Pose2& guess);

// The runner-up of the same search: the exact lattice maximum among the poses whose
// translation is more than `distance` metres (per axis, rounded down to whole cells) from
// `best`'s, at any yaw. A place that matches as well elsewhere in the window (a corridor's
// length, a row of equal rooms) is ambiguous (Olson ICRA 2009 §VI; Olson, "Recognizing
// places using spectrally clustered local matches", RAS 2009: accept a match only when it
// is unique).
WideMatchResult runnerUpMatch(const MaxPyramid& pyramid, const WideMatchLattice& lattice,
                              const Pose2& guess, const Pose2& best, double distance);

// Every lattice pose scored at full resolution (for tests and benchmarks).
WideMatchResult bruteForceMatch(const ScoreRaster& raster, const WideMatchLattice& lattice,
                                const Pose2& guess);

// Convenience for a TiledGrid: likelihood scores (σ metres) over the region, the pyramid,
// and the branch-and-bound search from `guess`.
WideMatchResult wideMatch(const TiledGrid& grid, double sigma,
                          const std::vector<Eigen::Vector2f>& body, const Pose2& guess,
                          const WideMatchOptions& options);

// The loop-closing match of a revisit (Olson ICRA 2009; Hess et al. ICRA 2016 §V match a
// scan against submaps finished long before, not against the one being built): the
// endpoints that, seen from the local match's pose `local`, fall on old map (tiles stamped
// before `before`, metres of odometry: TiledGrid::stampOfCell) are matched by the wide
// search against the old map alone (oldMapScores()), and the local pose's neighbourhood
// (±kLocalCells cells, ±kLocalYawSteps yaw steps: a lattice maximum like the candidate)
// on the same raster with the same endpoints. Neither the drifted map written since the
// robot left the place (it explains the scan best near the drifted pose) nor the
// endpoints that look at it take part: scored with them, a corridor's recent walls would
// be slid along its axis onto old walls. Means are over those endpoints (every
// beamStride-th of `body`).
struct OldMapMatch {
  static constexpr std::size_t kMinEndpoints = 20;  // fewer on old map: no match (means 0)
  static constexpr int kLocalCells = 2, kLocalYawSteps = 3;
  static constexpr double kDistinctDistance = 0.5;  // m: a runner-up is this far or farther
  WideMatchResult candidate;                        // the lattice maximum of the old-map scores
  double runnerUpMeanScore = 0.0;                   // runnerUpMatch() of it, kDistinctDistance away
  double localMeanScore = 0.0;                      // the best of the local neighbourhood on them
  std::vector<Eigen::Vector2f> endpoints;           // body frame: those on old map at `local`
  // The loop closes when the candidate beats by `margin` both the local match and every
  // pose kDistinctDistance or farther from it: better than where the robot thinks it is,
  // and unique in the window (a false closure slides along a corridor or onto a twin).
  bool closes(double margin) const {
    return candidate.meanScore - std::max(localMeanScore, runnerUpMeanScore) >= margin;
  }
};
OldMapMatch oldMapMatch(const TiledGrid& grid, double sigma,
                        const std::vector<Eigen::Vector2f>& body, const Pose2& guess,
                        const Pose2& local, const WideMatchOptions& options, double before);
// The same over the pf engine's map (occupancyScores()), aged by the pf engine's stamps.
OldMapMatch oldMapMatch(const OccupancyGrid& grid, const RevisitStamps& stamps,
                        const std::vector<Eigen::Vector2f>& body, const Pose2& guess,
                        const Pose2& local, const WideMatchOptions& options, double before);

// The same over the pf engine's map (occupancyScores()).
WideMatchResult wideMatch(const OccupancyGrid& grid, const std::vector<Eigen::Vector2f>& body,
                          const Pose2& guess, const WideMatchOptions& options);

}  // namespace pfslam
