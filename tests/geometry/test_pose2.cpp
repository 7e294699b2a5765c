// SE(2) composition, inverse and interpolation against hand-computed values.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "geometry/angle.h"
#include "geometry/pose2.h"

using pfslam::Pose2;

class TestPose2 : public QObject {
  Q_OBJECT
 private slots:
  void composeKnown() {
    const Pose2 a{1.0, 2.0, std::numbers::pi / 2};
    const Pose2 b{1.0, 0.0, 0.0};
    const Pose2 c = a * b;  // one metre along a's x axis = world +y
    QVERIFY(std::abs(c.x - 1.0) < 1e-12);
    QVERIFY(std::abs(c.y - 3.0) < 1e-12);
    QVERIFY(std::abs(c.theta - std::numbers::pi / 2) < 1e-12);
  }
  void inverseIsIdentity() {
    const Pose2 a{0.3, -1.2, 2.9};
    const Pose2 e = a * a.inverse();
    QVERIFY(std::abs(e.x) < 1e-12 && std::abs(e.y) < 1e-12 && std::abs(e.theta) < 1e-12);
  }
  void betweenRecoversDelta() {
    const Pose2 a{2.0, 1.0, -0.7}, d{0.5, 0.1, 0.2};
    const Pose2 r = Pose2::between(a, a * d);
    QVERIFY(std::abs(r.x - 0.5) < 1e-12 && std::abs(r.y - 0.1) < 1e-12);
    QVERIFY(std::abs(r.theta - 0.2) < 1e-12);
  }
  void wrapAngle() {
    QVERIFY(std::abs(pfslam::wrapAngle(3 * std::numbers::pi) - std::numbers::pi) < 1e-12);
    QVERIFY(std::abs(pfslam::wrapAngle(-0.5 - 4 * std::numbers::pi) + 0.5) < 1e-12);
  }
  void interpolateShortArc() {
    const Pose2 a{0, 0, 3.0}, b{2, 2, -3.0};
    const Pose2 m = pfslam::interpolate(a, b, 0.5);
    QVERIFY(std::abs(m.x - 1.0) < 1e-12);
    QVERIFY(std::abs(std::abs(m.theta) - std::numbers::pi) < 1e-9);  // across ±pi, not 0
  }
};

QTEST_GUILESS_MAIN(TestPose2)
#include "test_pose2.moc"
