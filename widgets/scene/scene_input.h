#pragma once
// What one map view shows: the primary engine's snapshot and, optionally, a second
// engine (dead reckoning beside the particle filter) and the ground truth.
#include <memory>
#include <vector>

#include "data/dataset.h"
#include "geometry/pose2.h"
#include "slam/snapshot.h"

namespace pfslam {

struct SceneInput {
  // Drawn as grid, particles, scan, robot and the PF trajectory. May be null.
  SnapshotPtr primary;
  // A second engine (usually dead reckoning): its trajectory and robot are drawn in
  // the DR colour. May be null.
  SnapshotPtr secondary;
  // An explicit dead-reckoning trajectory, used when `secondary` is null.
  std::vector<TimedPose> deadReckoning;
  // Reference trajectory (simulated runs). Kept by pointer; rebuilt only when the
  // pointer changes. May be null.
  std::shared_ptr<const GroundTruth> groundTruth;
};

}  // namespace pfslam
