// Simulated sensors: determinism, LiDAR against the true occupancy, dropouts, wheel
// ticks against the true path, gyro bias, and visible dead-reckoning drift.
#include <QtTest>

#include <cmath>
#include <cstring>

#include "common/error.h"
#include "geometry/angle.h"
#include "sim/sim_robot.h"
#include "sim/sim_sensors.h"
#include "sim/simulator.h"

using namespace pfslam;
using namespace pfslam::sim;

namespace {

SimOptions shortRun(std::uint64_t seed, double duration) {
  SimOptions o;
  o.seed = seed;
  o.path.duration = duration;
  o.sensors.rgbdRate = 0.25;
  return o;
}

Pose2 truePoseAt(const std::vector<TimedPose>& poses, double t) {
  const auto it = std::lower_bound(poses.begin(), poses.end(), t,
                                   [](const TimedPose& p, double s) { return p.t < s; });
  if (it == poses.begin()) return it->pose;
  if (it == poses.end()) return poses.back().pose;
  const TimedPose& a = *(it - 1);
  return interpolate(a.pose, it->pose, (t - a.t) / (it->t - a.t));
}

// Range along a ray in a GroundTruth occupancy raster, marched in 5 mm steps.
double marchOccupancy(const GroundTruth& gt, const Eigen::Vector2d& o, double a, double maxRange) {
  for (double r = 0.0; r < maxRange; r += 0.005) {
    const int col =
        static_cast<int>(std::floor((o.x() + r * std::cos(a) - gt.originX) / gt.resolution));
    const int row =
        static_cast<int>(std::floor((o.y() + r * std::sin(a) - gt.originY) / gt.resolution));
    if (col < 0 || row < 0 || col >= gt.occupancy.cols || row >= gt.occupancy.rows) break;
    if (gt.occupancy.at<unsigned char>(row, col) != 0) return r;
  }
  return std::numeric_limits<double>::infinity();
}

bool sameImages(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

}  // namespace

class TestSimSensors : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { demo_ = simulate(shortRun(1, 60.0)); }

  void sameSeedIdenticalRecords() {
    const Dataset b = simulate(shortRun(1, 60.0));
    const Dataset& a = demo_;
    QCOMPARE(a.wheelTicks.size(), b.wheelTicks.size());
    for (std::size_t k = 0; k < a.wheelTicks.size(); ++k) {
      QCOMPARE(a.wheelTicks[k].t, b.wheelTicks[k].t);
      QCOMPARE(a.wheelTicks[k].left, b.wheelTicks[k].left);
      QCOMPARE(a.wheelTicks[k].right, b.wheelTicks[k].right);
    }
    QCOMPARE(a.imu.size(), b.imu.size());
    for (std::size_t k = 0; k < a.imu.size(); ++k) {
      QVERIFY(a.imu[k].t == b.imu[k].t && a.imu[k].angularVelocity == b.imu[k].angularVelocity &&
              a.imu[k].linearAcceleration == b.imu[k].linearAcceleration);
    }
    QCOMPARE(a.scans.size(), b.scans.size());
    for (std::size_t k = 0; k < a.scans.size(); ++k) {
      QCOMPARE(a.scans[k].t, b.scans[k].t);
      QVERIFY(a.scans[k].ranges == b.scans[k].ranges);
    }
    QCOMPARE(a.rgbd.size(), b.rgbd.size());
    QVERIFY(!a.rgbd.empty());
    for (std::size_t k = 0; k < a.rgbd.size(); ++k) {
      QVERIFY(sameImages(a.rgbd[k].disparity, b.rgbd[k].disparity));
      QVERIFY(sameImages(a.rgbd[k].rgb, b.rgbd[k].rgb));
    }
  }

  void differentSeedDifferentRecords() {
    const Dataset b = simulate(shortRun(2, 60.0));
    QVERIFY(b.scans.size() == demo_.scans.size());
    std::size_t differing = 0;
    for (std::size_t k = 0; k < b.scans.size(); ++k)
      differing += b.scans[k].ranges != demo_.scans[k].ranges;
    QVERIFY(differing > b.scans.size() * 9 / 10);
  }

  void streamRatesAndShapes() {
    const Dataset& d = demo_;
    const double span = d.endTime() - d.startTime();
    QVERIFY(std::abs(d.wheelTicks.size() / span - 40.0) < 1.0);
    QVERIFY(std::abs(d.imu.size() / span - 100.0) < 2.0);
    QVERIFY(std::abs(d.scans.size() / span - 20.0) < 1.0);
    QCOMPARE(d.scans.front().ranges.size(), std::size_t{1081});
    QVERIFY(std::abs(d.scans.front().angleMin - degToRad(-135.0)) < 1e-6);
    QVERIFY(std::abs(d.scans.front().angle(1080) - degToRad(135.0)) < 1e-5);
    QCOMPARE(d.rgbd.front().disparity.type(), CV_16UC1);
    QCOMPARE(d.rgbd.front().rgb.type(), CV_8UC3);
    QCOMPARE(d.rgbd.front().rgb.cols, 640);
    QCOMPARE(d.rgbd.front().rgb.rows, 480);
    QVERIFY(d.robot.motionSource == MotionSource::WheelsAndGyro);
    for (std::size_t k = 1; k < d.scans.size(); ++k) QVERIFY(d.scans[k].t > d.scans[k - 1].t);
  }

  // Valid beams agree with ray casting at the true LiDAR pose: exactly (within the
  // range noise, 1 cm) against the world's own raster, and against the 0.05 m true
  // occupancy within its cell size (beams grazing a wall may differ more: a coarse cell
  // is occupied when any part of it is). Invalid beams are the dropouts (~2 %), 0 m.
  void lidarMatchesTrueOccupancy() {
    const Dataset& d = demo_;
    const GroundTruth& gt = *d.groundTruth;
    const Simulation sim(shortRun(1, 60.0));
    const Pose2 mount = d.robot.lidarPose2();
    std::size_t valid = 0, exact = 0, agree = 0, invalid = 0, total = 0;
    for (std::size_t k = 0; k < d.scans.size(); k += 25) {
      const Scan& s = d.scans[k];
      const Pose2 lidar = truePoseAt(gt.poses, s.t) * mount;
      const std::vector<double> ideal = idealRanges(sim.world(), lidar, SensorOptions{});
      for (std::size_t i = 0; i < s.ranges.size(); i += 4) {
        ++total;
        if (!s.valid(i)) {
          ++invalid;
          QCOMPARE(s.ranges[i], 0.0F);
          continue;
        }
        ++valid;
        exact += std::abs(s.ranges[i] - ideal[i]) < 0.05;  // 5 sigma
        const double marched =
            marchOccupancy(gt, {lidar.x, lidar.y}, lidar.theta + s.angle(i), 31.0);
        agree += std::abs(s.ranges[i] - marched) < 0.1;
      }
    }
    const double dropout = static_cast<double>(invalid) / static_cast<double>(total);
    QVERIFY2(dropout > 0.012 && dropout < 0.03, qPrintable(QString::number(dropout)));
    QVERIFY2(exact > 0.999 * valid, qPrintable(QString("%1 of %2").arg(exact).arg(valid)));
    QVERIFY2(agree > 0.97 * valid, qPrintable(QString("%1 of %2").arg(agree).arg(valid)));
  }

  // Wheel ticks · 0.0022 m integrated along the true heading reproduce the true path
  // within the modelled wheel errors (scale 2.5–3.5 %, slip noise, quantisation).
  void wheelTicksFollowTruePath() {
    const Dataset& d = demo_;
    const std::vector<TimedPose>& poses = d.groundTruth->poses;
    double x = 0, y = 0, travelled = 0, worst = 0;
    for (std::size_t k = 1; k < d.wheelTicks.size(); ++k) {
      const WheelTicks& w = d.wheelTicks[k];
      const double ds = 0.5 * (w.left + w.right) * kMetresPerTick;
      const double heading =
          0.5 * (truePoseAt(poses, d.wheelTicks[k - 1].t).theta + truePoseAt(poses, w.t).theta);
      x += ds * std::cos(heading);
      y += ds * std::sin(heading);
      travelled += std::abs(ds);
      const Pose2 truth = truePoseAt(poses, w.t);
      const double error = std::hypot(x - truth.x, y - truth.y);
      worst = std::max(worst, error / (travelled + 1.0));
      QVERIFY2(error < 0.05 * travelled + 0.05,
               qPrintable(QString("%1 m after %2 m").arg(error).arg(travelled)));
    }
    QVERIFY(travelled > 15.0);
    QVERIFY(worst > 0.005);  // the modelled wheel error is visible, not zero
    // Ticks scaled by the true tyre circumference recover the distance within 1 %.
    const double scale = 0.5 * (SensorOptions{}.wheelScaleLeft + SensorOptions{}.wheelScaleRight);
    const Simulation sim(shortRun(1, 60.0));
    QVERIFY(std::abs(travelled * scale - sim.path().length()) < 0.01 * sim.path().length());
  }

  void gyroHasSmallBias() {
    const Dataset& d = demo_;
    const Simulation sim(shortRun(1, 60.0));
    double sum = 0.0;
    for (const ImuSample& m : d.imu) sum += m.angularVelocity.z() - 1.01 * sim.path().at(m.t).omega;
    const double bias = sum / static_cast<double>(d.imu.size());
    QVERIFY2(std::abs(bias) > 0.0008 && std::abs(bias) < 0.002, qPrintable(QString::number(bias)));
  }

  // Pure dead reckoning (ticks + gyro) drifts visibly over a full trip but stays
  // plausible: a few degrees of heading, some tenths of a metre of position.
  void deadReckoningDriftsVisibly() {
    SimOptions o;
    o.seed = 1;
    o.sensors.rgbdRate = 0.0;
    const Dataset d = simulate(o);
    const std::vector<TimedPose>& poses = d.groundTruth->poses;
    double x = 0, y = 0, th = 0, worst = 0;
    std::size_t j = 0;
    for (std::size_t k = 1; k < d.wheelTicks.size(); ++k) {
      const double ta = d.wheelTicks[k - 1].t, tb = d.wheelTicks[k].t;
      double w = 0;
      int n = 0;
      for (; j < d.imu.size() && d.imu[j].t <= tb; ++j) {
        if (d.imu[j].t > ta) w += d.imu[j].angularVelocity.z(), ++n;
      }
      if (n > 0) w /= n;
      const double ds = 0.5 * (d.wheelTicks[k].left + d.wheelTicks[k].right) * kMetresPerTick;
      x += ds * std::cos(th);
      y += ds * std::sin(th);
      th += w * (tb - ta);
      const Pose2 truth = truePoseAt(poses, tb);
      worst = std::max(worst, std::hypot(x - truth.x, y - truth.y));
    }
    const double headingDrift = std::abs(wrapAngle(th - poses.back().pose.theta));
    QVERIFY2(headingDrift > degToRad(3.0) && headingDrift < degToRad(30.0),
             qPrintable(QString::number(radToDeg(headingDrift))));
    QVERIFY2(worst > 0.5 && worst < 6.0, qPrintable(QString::number(worst)));
  }

  void rejectsBadOptions() {
    SimOptions o = shortRun(1, 5.0);
    o.sensors.lidarRate = 0.0;
    QVERIFY_THROWS_EXCEPTION(pfslam::ConfigError, simulate(o));
  }

 private:
  Dataset demo_;
};

QTEST_GUILESS_MAIN(TestSimSensors)
#include "test_sim_sensors.moc"
