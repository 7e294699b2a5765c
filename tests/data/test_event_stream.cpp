// The event stream merges streams in time order and turns raw units into motion.
#include <QtTest>

#include <cmath>

#include "data/event_stream.h"

using namespace pfslam;

class TestEventStream : public QObject {
  Q_OBJECT
 private slots:
  void wheelsAndGyroGiveDiffDriveMotion() {
    Dataset d;
    d.robot.motionSource = MotionSource::WheelsAndGyro;
    d.robot.metresPerTickLeft = d.robot.metresPerTickRight = 0.0022;
    d.wheelTicks = {{0.0, 0, 0}, {0.025, 10, 20}, {0.05, 10, 10}};
    for (int i = 0; i <= 5; ++i) {
      ImuSample s;
      s.t = 0.01 * i;
      s.angularVelocity.z() = 0.5;
      d.imu.push_back(s);
    }
    Scan scan;
    scan.t = 0.025;
    scan.ranges = {1.0F};
    d.scans.push_back(scan);
    const auto ev = buildEventStream(d);
    QCOMPARE(ev.size(), std::size_t(3));
    QCOMPARE(int(ev[0].kind), int(EventKind::Motion));  // motion before scan at equal t
    QCOMPARE(int(ev[1].kind), int(EventKind::Scan));
    QVERIFY(std::abs(ev[0].motion.tau - 0.025) < 1e-12);
    QVERIFY(std::abs(ev[0].motion.v - 15 * 0.0022 / 0.025) < 1e-9);
    QVERIFY(std::abs(ev[0].motion.omega - 0.5) < 1e-12);
  }
  void fogDeltasAreSummedOverTheInterval() {
    Dataset d;
    d.robot.motionSource = MotionSource::WheelsAndGyro;
    d.robot.metresPerTickLeft = d.robot.metresPerTickRight = 0.01;
    d.wheelTicks = {{0.0, 0, 0}, {0.1, 5, 5}};
    for (int i = 1; i <= 10; ++i) {
      FogSample f;
      f.t = 0.01 * i;
      f.delta.z() = 0.002;
      d.fog.push_back(f);
    }
    const auto ev = buildEventStream(d);
    QCOMPARE(ev.size(), std::size_t(1));
    QVERIFY(std::abs(ev[0].motion.omega - 0.02 / 0.1) < 1e-9);
  }
  void scanOdometryGivesRelativeDeltas() {
    Dataset d;
    d.robot.motionSource = MotionSource::Odometry;
    for (int i = 0; i < 3; ++i) {
      Scan s;
      s.t = i;
      s.odometry = Pose2{double(i), 0.0, 0.5 * i};
      d.scans.push_back(s);
    }
    const auto ev = buildEventStream(d);
    QCOMPARE(ev.size(), std::size_t(5));
    QCOMPARE(int(ev[1].kind), int(EventKind::Motion));
    const Pose2 delta = ev[1].motion.delta;  // from (0,0,0) to (1,0,0.5)
    QVERIFY(std::abs(delta.x - 1.0) < 1e-12 && std::abs(delta.theta - 0.5) < 1e-12);
  }
  void timeRangeFilters() {
    Dataset d;
    for (int i = 0; i < 10; ++i) {
      Scan s;
      s.t = i;
      d.scans.push_back(s);
    }
    EventStreamOptions o;
    o.startTime = 2.5;
    o.endTime = 6.0;
    const auto ev = buildEventStream(d, o);
    QCOMPARE(ev.size(), std::size_t(4));  // t = 3, 4, 5, 6
    QCOMPARE(ev.front().index, std::size_t(3));
  }
};

QTEST_GUILESS_MAIN(TestEventStream)
#include "test_event_stream.moc"
