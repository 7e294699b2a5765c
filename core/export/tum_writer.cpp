#include "export/tum_writer.h"

#include <cmath>
#include <limits>
#include <ostream>

#include "common/atomic_file.h"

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

}  // namespace pfslam
