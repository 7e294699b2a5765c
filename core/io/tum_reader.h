#pragma once
// TUM trajectory files (Sturm et al., IROS 2012): one line per pose,
// "t x y z qx qy qz qw" — time stamp (s), position (m), orientation quaternion; planar
// poses have z = 0 and a rotation about z. The writer is export/tum_writer.h.
#include <filesystem>
#include <vector>

#include "geometry/pose2.h"

namespace pfslam {

// Reads a TUM file ('#' lines skipped); the heading is the yaw of the quaternion.
// Throws DataError naming the file and line for malformed lines.
std::vector<TimedPose> readTumTrajectory(const std::filesystem::path& file);

}  // namespace pfslam
