// SimPath: a closed, collision-free route at realistic speed round the corridor loops.
#include <QtTest>

#include <cmath>

#include "common/error.h"
#include "geometry/angle.h"
#include "sim/sim_path.h"
#include "sim/sim_world.h"

using namespace pfslam;
using namespace pfslam::sim;

class TestSimPath : public QObject {
  Q_OBJECT

 private slots:
  void closedSmoothAndClear() {
    for (std::uint64_t seed : {1, 2, 4}) {
      const SimWorld w = SimWorld::generate(seed);
      const SimPath p = SimPath::drive(w.layout().route, {});
      const PathState& s0 = p.states().front();
      const PathState& s1 = p.states().back();
      QCOMPARE(s0.x, 0.0);
      QCOMPARE(s0.y, 0.0);
      QCOMPARE(s0.heading, 0.0);  // starts at the identity pose, heading +x
      QVERIFY2(std::hypot(s1.x, s1.y) < 0.05, qPrintable(QString("end %1 %2").arg(s1.x).arg(s1.y)));
      QVERIFY(std::abs(wrapAngle(s1.heading)) < degToRad(3.0));
      QVERIFY(std::abs(s1.v) < 1e-3);
      // Net heading change of a figure-eight: one loop left, one loop right → 0.
      QVERIFY(std::abs(s1.heading) < degToRad(3.0));
      QVERIFY(p.duration() > 120.0 && p.duration() < 240.0);  // 2–4 minutes
      QVERIFY(std::abs(p.length() - p.referenceLength()) < 0.05 * p.referenceLength());
      double vMax = 0.0, wMax = 0.0, clearance = 1e9, dv = 0.0;
      for (std::size_t k = 1; k < p.states().size(); ++k) {
        const PathState& a = p.states()[k - 1];
        const PathState& b = p.states()[k];
        vMax = std::max(vMax, b.v);
        wMax = std::max(wMax, std::abs(b.omega));
        dv = std::max(dv, std::abs(b.v - a.v) / (b.t - a.t));
        QVERIFY(b.v >= 0.0);
        if (k % 50 == 0) clearance = std::min(clearance, w.clearance({b.x, b.y}));
      }
      QVERIFY(vMax > 0.3 && vMax <= 0.35 + 1e-9);
      QVERIFY(wMax < 1.0);
      QVERIFY(dv <= 0.3 + 1e-6);  // bounded acceleration
      QVERIFY(clearance > 0.35);  // the robot (radius ~0.3 m) never touches a wall
    }
  }

  void fixedDurationRepeatsTheRoute() {
    const SimWorld w = SimWorld::generate(1);
    PathOptions o;
    o.duration = 30.0;
    const SimPath p = SimPath::drive(w.layout().route, o);
    QVERIFY(std::abs(p.duration() - 30.0) < 0.002);
    QVERIFY(p.length() > 8.0);
    o.duration = 400.0;  // longer than one trip: goes on round the route
    const SimPath q = SimPath::drive(w.layout().route, o);
    QVERIFY(std::abs(q.duration() - 400.0) < 0.002);
    QVERIFY(q.length() > 1.5 * q.referenceLength());
  }

  void interpolatesStates() {
    const SimWorld w = SimWorld::generate(1);
    const SimPath p = SimPath::drive(w.layout().route, {});
    const PathState a = p.at(50.0), b = p.at(50.001);
    const PathState m = p.at(50.0005);
    QVERIFY(std::abs(m.x - 0.5 * (a.x + b.x)) < 1e-9);
    QVERIFY(std::abs(m.distance - 0.5 * (a.distance + b.distance)) < 1e-9);
    QCOMPARE(p.at(-1.0).x, p.states().front().x);
    QCOMPARE(p.at(1e6).x, p.states().back().x);
  }

  void rejectsOpenRouteAndOverlongRun() {
    PathOptions o;
    o.duration = kMaxDuration + 1.0;
    QVERIFY_THROWS_EXCEPTION(pfslam::ConfigError,
                             SimPath::drive(SimWorld::generate(1).layout().route, o));
    QVERIFY_THROWS_EXCEPTION(pfslam::ConfigError,
                             SimPath::drive({{0, 0}, {1, 0}, {1, 1}}, PathOptions{}));
  }
};

QTEST_GUILESS_MAIN(TestSimPath)
#include "test_sim_path.moc"
