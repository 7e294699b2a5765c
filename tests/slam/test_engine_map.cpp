// EngineMap: one trajectory pose per scan; with MappingOptions::updateDistance /
// updateAngle the grid integrates a scan only after enough motion since the last one.
#include <QtTest>

#include "slam/engine_map.h"

using namespace pfslam;

class TestEngineMap : public QObject {
  Q_OBJECT
 private slots:
  void everyScanByDefault() {
    EngineMap map{SlamOptions{}};
    map.reset();
    for (int i = 0; i < 3; ++i) QVERIFY(map.integrate(i, Pose2{}));
    QCOMPARE(map.trajectory().size(), std::size_t(3));
  }
  void integratesOnlyAfterMotion() {
    SlamOptions o;
    o.mapping.updateDistance = 0.5;  // m
    o.mapping.updateAngle = 0.2;     // rad
    EngineMap map{o};
    map.reset();
    const auto revision = [&] { return map.grid().revision(); };
    QVERIFY(map.integrate(0.0, Pose2{}));  // the first scan always
    const auto r0 = revision();
    QVERIFY(!map.integrate(1.0, Pose2{0.3, 0.0, 0.1}));   // 0.3 m, 0.1 rad: skipped
    QCOMPARE(revision(), r0);                             // grid untouched
    QVERIFY(!map.integrate(2.0, Pose2{0.3, 0.39, 0.0}));  // 0.49 m from the last integrated
    QVERIFY(map.integrate(3.0, Pose2{0.3, 0.4, 0.0}));    // 0.5 m: integrated
    QVERIFY(revision() > r0);
    QVERIFY(!map.integrate(4.0, Pose2{0.3, 0.4, 0.19}));
    QVERIFY(map.integrate(5.0, Pose2{0.3, 0.4, -0.2}));  // turned 0.2 rad
    // Every scan still has its pose in the trajectory.
    QCOMPARE(map.trajectory().size(), std::size_t(6));
    QCOMPARE(map.trajectory()[1].pose.x, 0.3);
    // reset() forgets the last integrated pose: the next scan integrates again.
    map.reset();
    QVERIFY(map.integrate(0.0, Pose2{0.3, 0.4, -0.2}));
  }
  void distanceOnlyIgnoresTurning() {
    SlamOptions o;
    o.mapping.updateDistance = 0.5;  // updateAngle 0: rotation alone never integrates
    EngineMap map{o};
    map.reset();
    QVERIFY(map.integrate(0.0, Pose2{}));
    QVERIFY(!map.integrate(1.0, Pose2{0.0, 0.0, 3.0}));
    QVERIFY(map.integrate(2.0, Pose2{0.6, 0.0, 3.0}));
  }
};

QTEST_GUILESS_MAIN(TestEngineMap)
#include "test_engine_map.moc"
