#pragma once
// Reader of the ground truth that `pfslam sim` writes beside an ECE276A dataset
// (core/sim/README.md): groundtruth.json (format "pfslam-sim-groundtruth", version 1:
// raster geometry and file names), the true body poses (TUM trajectory), the true
// occupancy (8-bit PNG, 255 occupied / 0 free) and the true floor colours (BGR PNG),
// rasters with row 0 at origin_y and rows growing with +y.
#include <filesystem>
#include <optional>

#include "data/dataset.h"

namespace pfslam {

// The ground truth in `folder`, or nullopt when it holds no groundtruth.json. Throws
// DataError naming the file when one of the files is missing or malformed.
std::optional<GroundTruth> readSimGroundTruth(const std::filesystem::path& folder);

}  // namespace pfslam
