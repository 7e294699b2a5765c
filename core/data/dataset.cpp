#include "data/dataset.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pfslam {
namespace {

template <typename Records, typename Fn>
void span(const Records& records, Fn&& fn) {
  if (!records.empty()) {
    fn(records.front().t);
    fn(records.back().t);
  }
}

template <typename Fn>
void forEachStreamSpan(const Dataset& d, Fn&& fn) {
  span(d.scans, fn);
  span(d.wheelTicks, fn);
  span(d.imu, fn);
  span(d.fog, fn);
  span(d.odometry, fn);
  span(d.joints, fn);
  span(d.rgbd, fn);
  span(d.stereo, fn);
}

}  // namespace

double Dataset::startTime() const {
  double t = std::numeric_limits<double>::infinity();
  forEachStreamSpan(*this, [&](double s) { t = std::min(t, s); });
  return std::isfinite(t) ? t : 0.0;
}

double Dataset::endTime() const {
  double t = -std::numeric_limits<double>::infinity();
  forEachStreamSpan(*this, [&](double s) { t = std::max(t, s); });
  return std::isfinite(t) ? t : 0.0;
}

}  // namespace pfslam
