#pragma once
// Trajectory metrics against a reference (Sturm et al., "A benchmark for the evaluation
// of RGB-D SLAM systems", IROS 2012): poses are associated by time stamp; the absolute
// trajectory error (ATE) is measured after the least-squares rigid SE(2) alignment of the
// estimate onto the reference (Umeyama, PAMI 1991, in 2D, without scale); the relative
// pose error (RPE) compares the motions between poses `delta` apart.
#include <cstddef>
#include <vector>

#include "eval/relations.h"
#include "geometry/pose2.h"

namespace pfslam {

struct PosePair {
  Pose2 estimate;
  Pose2 reference;
};

// Pairs each estimated pose with the reference pose nearest in time (within `tolerance`
// seconds); unmatched estimates are left out.
std::vector<PosePair> associateByTime(const std::vector<TimedPose>& estimate,
                                      const std::vector<TimedPose>& reference,
                                      double tolerance = 0.02);

// The rigid transform A minimising Σ |A·p_est − p_ref|² over the positions.
Pose2 alignSE2(const std::vector<PosePair>& pairs);

struct TrajectoryError {
  std::size_t pairs = 0;
  Pose2 alignment;             // estimate → reference frame
  double ateRmse = 0.0;        // m, after alignment
  MeanStd ate;                 // m
  double rpeTransRmse = 0.0;   // m
  double rpeRotRmseDeg = 0.0;  // deg
};

// ATE after alignment and RPE over pose pairs `delta` indices apart.
TrajectoryError compareTrajectories(const std::vector<TimedPose>& estimate,
                                    const std::vector<TimedPose>& reference, std::size_t delta = 1,
                                    double tolerance = 0.02);

}  // namespace pfslam
