#pragma once
// Writes TUM trajectory files (Sturm et al., IROS 2012): one line per pose,
// "t x y z qx qy qz qw" — time stamp (s), position (m), orientation quaternion; planar
// poses have z = 0 and a rotation about z, full double precision. The reader is
// io/tum_reader.h.
#include <filesystem>
#include <vector>

#include "geometry/pose2.h"

namespace pfslam {

// Writes atomically. Throws Error when the file cannot be written.
void writeTumTrajectory(const std::filesystem::path& file, const std::vector<TimedPose>& poses);

}  // namespace pfslam
