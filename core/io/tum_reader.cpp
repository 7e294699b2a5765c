#include "io/tum_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.h"

namespace pfslam {

std::vector<TimedPose> readTumTrajectory(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw DataError(file.string() + ": cannot open the trajectory");
  std::vector<TimedPose> poses;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    double t, x, y, z, qx, qy, qz, qw;
    if (!(fields >> t >> x >> y >> z >> qx >> qy >> qz >> qw) || !std::isfinite(t) ||
        !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(qz) || !std::isfinite(qw)) {
      throw DataError(file.string() + ":" + std::to_string(number) +
                      ": expected 8 numbers \"t x y z qx qy qz qw\"");
    }
    // Yaw of a general unit quaternion.
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    poses.push_back({t, Pose2{x, y, yaw}});
  }
  return poses;
}

}  // namespace pfslam
