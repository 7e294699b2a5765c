#include "data/event_stream.h"

#include <algorithm>
#include <cmath>

namespace pfslam {
namespace {

int kindOrder(EventKind k) { return static_cast<int>(k); }

// Mean gyro yaw rate (rad/s) over (t0, t1]: FOG yaw deltas summed and divided by the
// interval (reports 001/002), else the mean IMU z rate of the samples in the interval,
// else the nearest IMU sample (report 004 syncs each step to the nearest reading).
double yawRate(const Dataset& d, double t0, double t1, std::size_t& fogCursor,
               std::size_t& imuCursor) {
  const double tau = t1 - t0;
  if (!d.fog.empty()) {
    while (fogCursor < d.fog.size() && d.fog[fogCursor].t <= t0) ++fogCursor;
    double sum = 0.0;
    std::size_t k = fogCursor;
    for (; k < d.fog.size() && d.fog[k].t <= t1; ++k) sum += d.fog[k].delta.z();
    fogCursor = k;
    return tau > 0.0 ? sum / tau : 0.0;
  }
  if (d.imu.empty()) return 0.0;
  while (imuCursor < d.imu.size() && d.imu[imuCursor].t <= t0) ++imuCursor;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = imuCursor; k < d.imu.size() && d.imu[k].t <= t1; ++k, ++n) {
    sum += d.imu[k].angularVelocity.z();
  }
  if (n > 0) return sum / static_cast<double>(n);
  const std::size_t j = std::min(imuCursor, d.imu.size() - 1);
  const std::size_t i = j > 0 ? j - 1 : j;
  const bool nearerI = std::abs(d.imu[i].t - t1) < std::abs(d.imu[j].t - t1);
  return d.imu[nearerI ? i : j].angularVelocity.z();
}

void appendWheelMotion(const Dataset& d, std::vector<Event>& out) {
  std::size_t fogCursor = 0, imuCursor = 0;
  const RobotModel& r = d.robot;
  for (std::size_t k = 1; k < d.wheelTicks.size(); ++k) {
    const WheelTicks& a = d.wheelTicks[k - 1];
    const WheelTicks& b = d.wheelTicks[k];
    Event e;
    e.t = b.t;
    e.kind = EventKind::Motion;
    e.motion.kind = MotionInput::Kind::DiffDrive;
    e.motion.tau = b.t - a.t;
    const double distance = 0.5 * (b.left * r.metresPerTickLeft + b.right * r.metresPerTickRight);
    e.motion.v = e.motion.tau > 0.0 ? distance / e.motion.tau : 0.0;
    e.motion.omega = yawRate(d, a.t, b.t, fogCursor, imuCursor);
    out.push_back(e);
  }
}

void appendOdometryDelta(double t, const Pose2& from, const Pose2& to, std::vector<Event>& out) {
  Event e;
  e.t = t;
  e.kind = EventKind::Motion;
  e.motion.kind = MotionInput::Kind::OdometryDelta;
  e.motion.delta = Pose2::between(from, to);
  out.push_back(e);
}

void appendOdometryMotion(const Dataset& d, const EventStreamOptions& o, std::vector<Event>& out) {
  const bool scansCarryOdometry =
      !d.scans.empty() &&
      std::all_of(d.scans.begin(), d.scans.end(), [](const Scan& s) { return s.odometry.has_value(); });
  if (scansCarryOdometry && (o.preferScanOdometry || d.odometry.empty())) {
    for (std::size_t k = 1; k < d.scans.size(); ++k) {
      appendOdometryDelta(d.scans[k].t, *d.scans[k - 1].odometry, *d.scans[k].odometry, out);
    }
    return;
  }
  for (std::size_t k = 1; k < d.odometry.size(); ++k) {
    appendOdometryDelta(d.odometry[k].t, d.odometry[k - 1].pose, d.odometry[k].pose, out);
  }
}

}  // namespace

std::vector<Event> buildEventStream(const Dataset& d, const EventStreamOptions& o) {
  std::vector<Event> events;
  events.reserve(d.scans.size() * 2 + d.wheelTicks.size() + d.rgbd.size() + d.stereo.size());
  if (d.robot.motionSource == MotionSource::WheelsAndGyro) {
    appendWheelMotion(d, events);
  } else {
    appendOdometryMotion(d, o, events);
  }
  for (std::size_t i = 0; i < d.scans.size(); ++i) {
    events.push_back({d.scans[i].t, EventKind::Scan, i, {}});
  }
  if (o.images) {
    for (std::size_t i = 0; i < d.rgbd.size(); ++i) {
      events.push_back({d.rgbd[i].t, EventKind::Rgbd, i, {}});
    }
    for (std::size_t i = 0; i < d.stereo.size(); ++i) {
      events.push_back({d.stereo[i].t, EventKind::Stereo, i, {}});
    }
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.t != b.t ? a.t < b.t : kindOrder(a.kind) < kindOrder(b.kind);
  });
  std::erase_if(events, [&](const Event& e) { return e.t < o.startTime || e.t > o.endTime; });
  return events;
}

}  // namespace pfslam
