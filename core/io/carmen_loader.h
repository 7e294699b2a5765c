#pragma once
// CARMEN log loader (.clf/.log, plain, gzip or bzip2): FLASER and ROBOTLASER1 scans
// with the odometry they carry, ODOM lines, PARAM laser settings (data/README.md).
#include "io/loader.h"

namespace pfslam {

class CarmenLoader : public Loader {
 public:
  // A time stamp may run back by up to this much (s) relative to the latest one of
  // its stream: the Intel log has 631 such FLASER glitches (up to 0.9 s). Those records
  // are stably re-sorted by time; a larger jump is a DataError naming the line.
  static constexpr double kMaxTimeReversal = 2.0;
  // Ranges below this (m) are "no measurement": SICK scanners report 0 for them.
  static constexpr float kMinRange = 1e-3F;
  // FLASER defaults: 180° field of view starting at −90°, SICK max range 80 m.
  static constexpr double kDefaultFovDeg = 180.0;
  static constexpr double kDefaultMaxRange = 80.0;

  std::string name() const override { return "carmen"; }
  int canRead(const std::string& path) const override;
  Dataset load(const std::string& path, const LoadOptions& options, const ProgressFn& progress,
               std::stop_token stop) const override;
};

}  // namespace pfslam
