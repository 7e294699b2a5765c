#include "io/trajectory_io.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace pfslam {

void writeTumTrajectory(const std::filesystem::path& file, const std::vector<TimedPose>& poses) {
  writeFileAtomically(file, [&](std::ostream& out) {
    out.precision(std::numeric_limits<double>::max_digits10);
    out << "# timestamp x y z qx qy qz qw\n";
    for (const TimedPose& p : poses) {
      const double half = 0.5 * p.pose.theta;
      out << p.t << ' ' << p.pose.x << ' ' << p.pose.y << " 0 0 0 " << std::sin(half) << ' '
          << std::cos(half) << '\n';
    }
  });
}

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
