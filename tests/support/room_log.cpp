#include "support/room_log.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

namespace pfslam::test {

namespace {

// Range from (x, y) along `angle` to the walls of the room [0, 10] × [0, 6] (metres).
double wallRange(double x, double y, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  double best = 1e9;
  if (c > 1e-9) best = std::min(best, (10.0 - x) / c);
  if (c < -1e-9) best = std::min(best, -x / c);
  if (s > 1e-9) best = std::min(best, (6.0 - y) / s);
  if (s < -1e-9) best = std::min(best, -y / s);
  return best;
}

}  // namespace

std::filesystem::path writeRoomLog(const std::filesystem::path& dir, const std::string& stem,
                                   int scans, double step) {
  std::ofstream log(dir / (stem + ".clf"));
  std::ofstream relations(dir / (stem + ".relations"));
  log << "# CARMEN Logfile (written by a workbench test)\n";
  log << "PARAM robot_front_laser_max 50.0 nohost 0\n";
  log.setf(std::ios::fixed);
  log.precision(4);
  relations.setf(std::ios::fixed);
  relations.precision(6);
  const double t0 = 1000.0;
  for (int i = 0; i < scans; ++i) {
    const double x = 2.0 + step * i, y = 3.0, t = t0 + 0.1 * i;
    log << "ODOM " << x << ' ' << y << " 0.0 0.3 0.0 0.0 " << t - 0.01 << " nohost " << t << '\n';
    log << "FLASER 180";
    for (int b = 0; b < 180; ++b) {
      const double angle = -std::numbers::pi / 2 + b * std::numbers::pi / 180.0;
      log << ' ' << wallRange(x, y, angle);
    }
    log << ' ' << x << ' ' << y << " 0.0 " << x << ' ' << y << " 0.0 " << t << " nohost " << t
        << '\n';
    if (i >= 10) relations << t0 + 0.1 * (i - 10) << ' ' << t << ' ' << 10 * step << " 0 0 0 0 0\n";
  }
  return dir / (stem + ".clf");
}

}  // namespace pfslam::test
