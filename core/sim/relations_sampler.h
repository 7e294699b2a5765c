#pragma once
// Ground-truth relations for a simulated run, sampled the way Kümmerle et al. ("On
// measuring the accuracy of SLAM algorithms", Autonomous Robots 27(4), 2009) build theirs
// for the CARMEN logs: the true relative motion between pairs of scan poses,
//  - along the path: nodes are taken every `nodeDistance` metres driven or
//    `nodeAngle` radians turned (whichever first), and each node is related to the
//    next (so rotation in place is scored as well as translation);
//  - between revisits: a node is related to the nearest earlier node at most
//    `revisitDistance` metres away and `revisitAngle` radians apart in heading that was
//    passed at least `revisitGap` metres of driving before (the loop closures).
// Relation times are the scans' time stamps (as the log's ipc_timestamps), deltas the
// true motion from t1's pose to t2's in t1's frame. Written as "t1 t2 dx dy dz droll
// dpitch dyaw" lines (readRelations in eval/relations.h reads them).
#include <filesystem>
#include <vector>

#include "eval/relations.h"
#include "geometry/pose2.h"

namespace pfslam::sim {

struct RelationSampling {
  double nodeDistance = 0.4;        // metres
  double nodeAngle = 0.35;          // rad (20°)
  double revisitDistance = 1.5;     // metres
  double revisitAngle = 1.0471976;  // rad (60°)
  double revisitGap = 15.0;         // metres driven between the two visits
};

struct SampledRelations {
  std::vector<Relation> relations;  // sequential ones first, then revisits
  std::size_t sequential = 0;
  std::size_t revisits = 0;
};

// `truth`: the true body pose at every scan time, in time order.
SampledRelations sampleRelations(const std::vector<TimedPose>& truth,
                                 const RelationSampling& sampling = {});

// Writes the relations (atomically), times in the shortest form that parses back to the
// same double, deltas to 1e-9 m / rad.
void writeRelations(const std::filesystem::path& file, const std::vector<Relation>& relations);

}  // namespace pfslam::sim
