#pragma once
// TUM trajectory files (Sturm et al., IROS 2012): one line per pose,
// "t x y z qx qy qz qw" — time stamp (s), position (m), orientation quaternion; planar
// poses have z = 0 and a rotation about z. Written with full double precision.
#include <filesystem>
#include <vector>

#include "geometry/pose2.h"

namespace pfslam {

// Writes atomically. Throws Error when the file cannot be written.
void writeTumTrajectory(const std::filesystem::path& file, const std::vector<TimedPose>& poses);
// Reads a TUM file ('#' lines skipped); the heading is the yaw of the quaternion.
// Throws DataError naming the file and line for malformed lines.
std::vector<TimedPose> readTumTrajectory(const std::filesystem::path& file);

}  // namespace pfslam
