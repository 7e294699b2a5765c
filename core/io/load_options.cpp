#include "io/load_options.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace pfslam {
namespace {

void decimate(Scan& scan, int k) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); i += static_cast<std::size_t>(k)) {
    scan.ranges[out++] = scan.ranges[i];
  }
  scan.ranges.resize(out);
  scan.angleIncrement *= static_cast<float>(k);
}

template <typename Records>
void keepTimeRange(Records& records, double t0, double t1) {
  std::erase_if(records, [&](const auto& r) { return r.t < t0 || r.t > t1; });
}

}  // namespace

void validateLoadOptions(const LoadOptions& o) {
  if (o.beamDecimation < 1) {
    throw DataError("load option beam decimation: expected an integer >= 1, got " +
                    std::to_string(o.beamDecimation));
  }
  if (o.maxRange && !(*o.maxRange > 0.0 && std::isfinite(*o.maxRange))) {
    throw DataError("load option max range: expected a positive finite value in metres");
  }
  if (o.flaserFovDeg && !(*o.flaserFovDeg > 0.0 && *o.flaserFovDeg <= 360.0)) {
    throw DataError("load option FLASER field of view: expected (0, 360] degrees");
  }
  if (!(o.timeBegin <= o.timeEnd) || o.timeBegin < 0.0 || !std::isfinite(o.timeBegin)) {
    throw DataError(
        "load option time range: expected 0 <= begin <= end, begin finite (seconds from start)");
  }
}

std::optional<std::pair<double, double>> timeWindow(const Dataset& d, const LoadOptions& o) {
  if (!(o.timeBegin > 0.0 || std::isfinite(o.timeEnd))) return std::nullopt;
  const double start = d.startTime();
  return std::pair{start + o.timeBegin, start + o.timeEnd};
}

void applyLoadOptions(Dataset& d, const LoadOptions& o) {
  validateLoadOptions(o);
  for (Scan& s : d.scans) {
    if (o.maxRange) s.rangeMax = static_cast<float>(*o.maxRange);
    if (o.beamDecimation > 1) decimate(s, o.beamDecimation);
  }
  if (o.beamDecimation > 1) d.metadata["lidar.beam_decimation"] = std::to_string(o.beamDecimation);
  if (const auto window = timeWindow(d, o)) keepTimeWindow(d, window->first, window->second);
}

void keepTimeWindow(Dataset& d, double t0, double t1) {
  const double start = d.startTime();  // before any record is dropped
  const std::size_t scans = d.scans.size();
  double lastScan = 0.0;
  for (const Scan& s : d.scans) lastScan = std::max(lastScan, s.t - start);
  keepTimeRange(d.scans, t0, t1);
  // A window that leaves a LiDAR dataset without scans is a mistake, not an empty run.
  if (scans > 0 && d.scans.empty()) {
    std::ostringstream msg;
    msg << "time range " << t0 - start << " to " << t1 - start
        << " s after the first time stamp holds none of the " << scans << " scans (they end at "
        << lastScan << " s)";
    throw DataError(msg.str());
  }
  keepTimeRange(d.wheelTicks, t0, t1);
  keepTimeRange(d.imu, t0, t1);
  keepTimeRange(d.fog, t0, t1);
  keepTimeRange(d.odometry, t0, t1);
  keepTimeRange(d.joints, t0, t1);
  keepTimeRange(d.rgbd, t0, t1);
  keepTimeRange(d.stereo, t0, t1);
}

}  // namespace pfslam
