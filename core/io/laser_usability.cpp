#include "io/laser_usability.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/error.h"
#include "geometry/angle.h"

namespace pfslam {

LaserUsability laserUsability(const Dataset& d) {
  LaserUsability u;
  u.scans = d.scans.size();
  if (d.scans.empty()) return u;
  std::vector<std::size_t> valid;
  valid.reserve(d.scans.size());
  for (const Scan& s : d.scans) {
    valid.push_back(s.validCount());
    u.beams = std::max(u.beams, s.ranges.size());
    if (s.ranges.size() > 1) {
      const double fov = std::abs(static_cast<double>(s.angleIncrement)) *
                         static_cast<double>(s.ranges.size() - 1);
      u.fovDeg = std::max(u.fovDeg, radToDeg(fov));
    }
  }
  const auto mid = valid.begin() + static_cast<std::ptrdiff_t>(valid.size() / 2);
  std::nth_element(valid.begin(), mid, valid.end());
  u.medianValidBeams = *mid;
  return u;
}

void checkLaserUsable(const Dataset& d) {
  const LaserUsability u = laserUsability(d);
  if (u.scans == 0) return;
  const std::string where = (d.sourcePath.empty() ? d.name : d.sourcePath) + ": ";
  if (u.medianValidBeams < kMinValidBeams) {
    throw DataError(where + "the laser has " + std::to_string(u.medianValidBeams) +
                    " valid beams per scan (median of " + std::to_string(u.scans) + " scans, " +
                    std::to_string(u.beams) + " beams each); the engines need at least " +
                    std::to_string(kMinValidBeams));
  }
  if (u.fovDeg < kMinLaserFovDeg) {
    char fov[32];
    std::snprintf(fov, sizeof fov, "%.1f", u.fovDeg);
    throw DataError(where + "the laser's field of view is " + fov + " deg (" +
                    std::to_string(u.beams) + " beams); the engines need at least " +
                    std::to_string(static_cast<int>(kMinLaserFovDeg)) + " deg");
  }
}

}  // namespace pfslam
