#pragma once
// The relations metric of Kümmerle et al., "On measuring the accuracy of SLAM
// algorithms", Autonomous Robots 27(4), 2009: for each relation (t1, t2, δ) with
// estimated poses p1, p2 the error is e = (p1⁻¹·p2)·δ⁻¹; the metric
// reports the mean ± standard deviation of |e_trans| (m) and |e_rot| (deg) and of their
// squares. Relation times are FLASER ipc timestamps, i.e. the trajectory's scan times.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "geometry/pose2.h"

namespace pfslam {

struct Relation {
  double t1 = 0.0, t2 = 0.0;
  Pose2 delta;  // true motion from the pose at t1 to the pose at t2, in t1's frame
};

// Reads "t1 t2 dx dy dz droll dpitch dyaw" lines (dz, droll, dpitch ignored; '#' and
// blank lines skipped). Throws DataError naming the file and line.
std::vector<Relation> readRelations(const std::filesystem::path& file);

struct MeanStd {
  double mean = 0.0;
  double std = 0.0;  // population standard deviation
};

struct RelationsError {
  std::size_t scored = 0;      // relations whose two times matched trajectory poses
  std::size_t unmatched = 0;   // relations with a time without a pose
  MeanStd translation;         // m
  MeanStd rotation;            // deg
  MeanStd translationSquared;  // m²
  MeanStd rotationSquared;     // deg²
};

// Scores `trajectory` (sorted by time). A relation time matches the pose with the
// nearest time stamp when it is within `tolerance` seconds; otherwise the relation is
// counted as unmatched.
RelationsError evaluateRelations(const std::vector<TimedPose>& trajectory,
                                 const std::vector<Relation>& relations, double tolerance = 1e-3);

// Mean and population standard deviation.
MeanStd meanStd(const std::vector<double>& values);

}  // namespace pfslam
