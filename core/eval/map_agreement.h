#pragma once
// Agreement of an estimated occupancy grid with the true occupancy of a simulated world.
// Every true cell is looked up in the estimate (through the estimate → truth alignment,
// e.g. the ATE alignment); cells the estimate classifies as known (free or occupied)
// are scored.
#include <cstddef>

#include "data/dataset.h"
#include "data/map_images.h"
#include "geometry/pose2.h"

namespace pfslam {

struct MapAgreement {
  std::size_t knownCells = 0;      // true cells whose estimate is free or occupied
  double accuracy = 0.0;           // fraction of known cells classified correctly
  double occupiedPrecision = 0.0;  // estimated occupied cells that are truly occupied
  double occupiedRecall = 0.0;     // truly occupied cells (inside the estimate) found occupied
};

// `estimateToTruth` maps the estimate's world frame into the truth frame.
MapAgreement compareMaps(const GridImage& estimate, const GroundTruth& truth,
                         const Pose2& estimateToTruth = {});

}  // namespace pfslam
