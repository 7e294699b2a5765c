#pragma once
// Laser-grid correlation (reports 000–004): for a pose hypothesis the scan's endpoints
// are placed in the map and the map values under them are summed, for every cell shift
// of a (2k+1)×(2k+1) neighbourhood and every yaw offset; the best shift is the match.
//
// Speed: for each yaw offset the endpoints are transformed once; for the binarised map
// the window of an endpoint is 2k+1 contiguous 16-byte row segments of the raster of the
// map tile holding the endpoint (its halo covers the window), which
// are added into 2k+1 byte vectors, so all (2k+1)² shifts cost 2k+1 vector adds per
// endpoint (flushed to 16-bit sums every 255 endpoints).
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose2.h"
#include "mapping/occupancy_grid.h"
#include "observation/correlation_options.h"

namespace pfslam {

struct MatchResult {
  double score = 0.0;  // correlation at the best shift (less the shift penalty)
  int dx = 0, dy = 0;  // best shift, cells (world axes)
  int yawIndex = 0;    // best yaw hypothesis, 0 … yawOffsets−1
  Pose2 pose;  // the hypothesis moved to the best shift (+ sub-cell part; − a degenerate part)
  // The direction (unit, world axes) along which the scan did not constrain the shift
  // (shift_degeneracy.h), when correlation.degeneracyRatio found one.
  std::optional<Eigen::Vector2d> degenerate;
};

// Scratch memory of one thread (reused, so steps do not allocate).
struct CorrelationWorkspace {
  std::vector<const std::uint8_t*> windowStart;  // each endpoint's window in its tile's raster
  std::vector<std::int32_t> scores;              // (2k+1)² sums of one yaw offset
  std::vector<float> logOddsScores;
  std::vector<double> penalised;    // yawOffsets × (2k+1)² penalised scores (sub-cell fit)
  std::vector<double> unpenalised;  // (2k+1)² scores of the best yaw (degeneracy test)
};

struct BestOffset;  // the best lattice offset of a search (correlation_matcher.cpp)

class CorrelationMatcher {
 public:
  explicit CorrelationMatcher(const CorrelationOptions& options);

  const CorrelationOptions& options() const { return options_; }
  int windowSide() const { return 2 * options_.windowHalfCells + 1; }
  // Yaw offset of hypothesis j (radians).
  double yawOffset(int j) const;

  // Scores every shift of the window for the endpoints `body` (body frame) seen from
  // `pose`: out[(dy + k)·(2k+1) + (dx + k)] for dx, dy in [−k, k].
  void scoreWindow(const OccupancyGrid& grid, const std::vector<Eigen::Vector2f>& body,
                   const Pose2& pose, CorrelationWorkspace& work, std::vector<double>& out) const;

  // The best shift over all yaw offsets. Ties go to the hypothesis nearest the
  // unshifted pose, so a flat correlation leaves the particle where it is.
  MatchResult match(const OccupancyGrid& grid, const std::vector<Eigen::Vector2f>& body,
                    const Pose2& pose, CorrelationWorkspace& work) const;

 private:
  // Sums of the binarised or smoothed raster (work.scores) and of the log-odds
  // (work.logOddsScores).
  void binaryScores(const OccupancyGrid& grid, const std::vector<Eigen::Vector2f>& body,
                    const Pose2& pose, CorrelationWorkspace& work) const;
  void logOddsScores(const OccupancyGrid& grid, const std::vector<Eigen::Vector2f>& body,
                     const Pose2& pose, CorrelationWorkspace& work) const;
  double yawSteps(int j) const;  // yaw offset of hypothesis j in yaw steps, centred on 0
  // The best yaw's window of scores without the shift prior (work.unpenalised).
  const double* unpenalisedScores(int j, CorrelationWorkspace& work) const;
  // The best stored offset within half a cell of the line across `flat` (unit vector).
  BestOffset bestAcross(const Eigen::Vector2d& flat, const CorrelationWorkspace& work) const;
  // The hypothesis moved to the best lattice offset, its sub-cell part (subCellRefine),
  // less any shift along the degenerate direction `flat` (degeneracyRatio).
  Pose2 refinedPose(double resolution, const Pose2& pose, const MatchResult& best,
                    const std::optional<Eigen::Vector2d>& flat, CorrelationWorkspace& work) const;

  CorrelationOptions options_;
};

}  // namespace pfslam
