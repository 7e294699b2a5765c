// The stress scenarios (sim/scenario.h, issue 12): each scenario's generated ground truth
// meets its specification for seeds 1–5 (turn rates and odometry-vs-truth heading
// disagreement between scans, corridor length and feature spacing, loop length and
// drift at the revisit, beam configurations), and a seed gives the same run every time.
#include <QtTest>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "geometry/angle.h"
#include "sim/scenario.h"

using namespace pfslam;
using namespace pfslam::sim;

namespace {

constexpr std::uint64_t kSeeds[] = {1, 2, 3, 4, 5};

// Heading change of the odometry and of the truth between two consecutive scans (rad).
struct Increment {
  double odometry, truth, t0, t1;
};

std::vector<Increment> headingIncrements(const ScenarioRun& run) {
  std::vector<Increment> out;
  const auto& scans = run.dataset.scans;
  for (std::size_t k = 1; k < scans.size(); ++k) {
    const double a = scans[k - 1].t - run.startTime, b = scans[k].t - run.startTime;
    out.push_back({wrapAngle(scans[k].odometry->theta - scans[k - 1].odometry->theta),
                   run.path.at(b).heading - run.path.at(a).heading, a, b});
  }
  return out;
}

// Centres (along x) of the door/alcove openings beside the lower or upper long side.
std::vector<double> featureCentres(const Layout& l, bool upper) {
  const double x0 = l.route[4].x(), x1 = l.route[1].x(), depth = l.route[2].y();
  const double c = l.corridorWidth;
  std::vector<double> xs;
  for (const Box& o : l.openings) {
    const double cx = 0.5 * (o.x0 + o.x1), cy = 0.5 * (o.y0 + o.y1);
    if (cx < x0 + c + 2.0 || cx > x1 - c - 2.0 || (cy > 0.5 * depth) != upper) continue;
    if (xs.empty() ||
        std::none_of(xs.begin(), xs.end(), [&](double x) { return std::abs(x - cx) < 1e-6; })) {
      xs.push_back(cx);
    }
  }
  std::sort(xs.begin(), xs.end());
  return xs;
}

}  // namespace

class TestSimScenarios : public QObject {
  Q_OBJECT

 private slots:
  void namesAndUnknownName() {
    QCOMPARE(scenarioNames(), (std::vector<std::string>{"fast-turns", "long-corridor", "big-loop",
                                                        "laser-variants"}));
    try {
      makeScenarioRun("fast-turn", 1);
      QFAIL("expected a ConfigError for an unknown scenario");
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      QVERIFY2(m.find("\"fast-turn\"") != std::string::npos, e.what());
      for (const auto& n : scenarioNames()) QVERIFY2(m.find(n) != std::string::npos, e.what());
    }
  }

  // In-place turns of 90–180°/s; during each, the odometry's heading increment between two
  // scans differs from the truth's by 10–20° at its worst; nowhere by more than 20°.
  void fastTurnsMeetSpec() {
    for (std::uint64_t seed : kSeeds) {
      const ScenarioRun run = makeScenarioRun("fast-turns", seed, false);
      QVERIFY(run.turns.size() >= 8);
      const auto inc = headingIncrements(run);
      double worstAnywhere = 0.0;
      for (const Increment& i : inc) {
        worstAnywhere = std::max(worstAnywhere, std::abs(wrapAngle(i.odometry - i.truth)));
      }
      QVERIFY2(radToDeg(worstAnywhere) <= 20.0,
               qPrintable(QString::number(radToDeg(worstAnywhere))));
      for (const InPlaceTurn& turn : run.turns) {
        const double peak = radToDeg(turn.peakRate);
        QVERIFY2(peak >= 90.0 - 1e-6 && peak <= 180.0 + 1e-6, qPrintable(QString::number(peak)));
        QVERIFY(std::abs(std::abs(turn.angle) - std::numbers::pi / 2) < 1e-9 ||
                std::abs(turn.angle) >= std::numbers::pi - 1e-9);
        double worst = 0.0;
        for (const Increment& i : inc) {
          if (i.t1 < turn.t0 || i.t0 > turn.t1) continue;
          worst = std::max(worst, std::abs(wrapAngle(i.odometry - i.truth)));
        }
        QVERIFY2(radToDeg(worst) >= 10.0 && radToDeg(worst) <= 20.0,
                 qPrintable(QString("seed %1: %2 deg").arg(seed).arg(radToDeg(worst))));
      }
      double lo = 1e9, hi = 0.0;
      for (const InPlaceTurn& turn : run.turns) {
        lo = std::min(lo, radToDeg(turn.peakRate));
        hi = std::max(hi, radToDeg(turn.peakRate));
      }
      qInfo("fast-turns seed %d: %.1f m, %zu turns at %.0f-%.0f deg/s, worst disagreement %.1f deg",
            static_cast<int>(seed), run.path.length(), run.turns.size(), lo, hi,
            radToDeg(worstAnywhere));
      QCOMPARE(run.dataset.scans.front().ranges.size(), std::size_t{0});  // not ray cast
      QCOMPARE(run.laser.beams, 360);
    }
  }

  // Long sides of 60–150 m; a door or alcove only every 10–20 m along them.
  void longCorridorMeetsSpec() {
    for (std::uint64_t seed : kSeeds) {
      const ScenarioRun run = makeScenarioRun("long-corridor", seed, false);
      const Layout& l = run.world.layout();
      const double length = l.route[1].x() - l.route[4].x();
      QCOMPARE(l.solids.size(), std::size_t{5});  // outer band + inner block: no pillars
      QVERIFY2(length >= 60.0 && length <= 150.0, qPrintable(QString::number(length)));
      for (bool upper : {false, true}) {
        const std::vector<double> xs = featureCentres(l, upper);
        // At least one feature per 20 m of wall clear of the corners.
        QVERIFY(static_cast<double>(xs.size()) >=
                (length - 2.0 * (l.corridorWidth + 1.0)) / 20.0 - 1.0);
        for (std::size_t k = 1; k < xs.size(); ++k) {
          const double gap = xs[k] - xs[k - 1];
          QVERIFY2(gap >= 10.0 - 1e-9 && gap <= 20.0 + 1e-9,
                   qPrintable(QString("seed %1: gap %2 m").arg(seed).arg(gap)));
        }
      }
      qInfo("long-corridor seed %d: long sides %.1f m, short %.1f m, %zu + %zu features",
            static_cast<int>(seed), length, l.route[2].y(), featureCentres(l, false).size(),
            featureCentres(l, true).size());
      // Once round and on along the start: the robot drives more than the loop.
      QVERIFY(run.path.length() > 2.0 * (length + l.route[2].y()));
      QVERIFY(run.laser.robotLaser);
      QCOMPARE(run.laser.beams, 181);
    }
  }

  // A 300–600 m loop, reached again after ≥ 3 m of accumulated odometry drift.
  void bigLoopMeetsSpec() {
    for (std::uint64_t seed : kSeeds) {
      const ScenarioRun run = makeScenarioRun("big-loop", seed, false);
      const Layout& l = run.world.layout();
      const double loop = 2.0 * (l.route[1].x() - l.route[4].x()) + 2.0 * l.route[2].y();
      QVERIFY2(loop >= 300.0 && loop <= 600.0, qPrintable(QString::number(loop)));
      // The first scan back within 1 m of the start after most of the loop.
      const Scan* back = nullptr;
      for (const Scan& s : run.dataset.scans) {
        const PathState p = run.path.at(s.t - run.startTime);
        if (p.distance > 0.9 * loop && std::hypot(p.x, p.y) < 1.0) {
          back = &s;
          break;
        }
      }
      QVERIFY2(back != nullptr, "the loop is not revisited");
      const Pose2 truth = run.path.pose(back->t - run.startTime);
      const double drift = std::hypot(back->odometry->x - truth.x, back->odometry->y - truth.y);
      QVERIFY2(drift >= 3.0, qPrintable(QString("seed %1: drift %2 m").arg(seed).arg(drift)));
      qInfo("big-loop seed %d: loop %.1f m, odometry drift at the revisit %.2f m",
            static_cast<int>(seed), loop, drift);
    }
  }

  // 180 × 1°, 181, 360 × 0.5°, 361 beams (and 360 over 179.5° as ROBOTLASER1), 80 m,
  // mounted ±5 cm off centre; beams without a return read 81.91 m.
  void laserVariantsMeetSpec() {
    const int beams[] = {180, 181, 360, 361, 360};
    const bool robotLaser[] = {false, true, false, true, true};
    for (std::uint64_t seed : kSeeds) {
      const ScenarioRun run = makeScenarioRun("laser-variants", seed, seed == 3);
      const LaserConfig& c = run.laser;
      QCOMPARE(c.beams, beams[seed - 1]);
      QCOMPARE(c.robotLaser, robotLaser[seed - 1]);
      QCOMPARE(c.rangeMax, 80.0);
      QVERIFY(std::abs(std::abs(c.mount.x) - 0.05) < 1e-12);
      QVERIFY(std::abs(c.mount.y) < 1e-12 || std::abs(std::abs(c.mount.y) - 0.05) < 1e-12);
      QVERIFY(robotLaser[seed - 1] || c.mount.y == 0.0);
      QCOMPARE(run.dataset.robot.lidarPose2().x, c.mount.x);
      const Scan& s = run.dataset.scans.front();
      QCOMPARE(s.rangeMax, 80.0F);
      const double step = radToDeg(s.angleIncrement);
      QVERIFY(std::abs(step - (beams[seed - 1] > 181 ? 0.5 : 1.0)) < 1e-5);
      QVERIFY(std::abs(radToDeg(s.angleMin) + 90.0) < 1e-5);
    }
    // Seed 3 was ray cast: no-return values appear and are invalid beams.
    const ScenarioRun run = makeScenarioRun("laser-variants", 3);
    std::size_t noReturn = 0, total = 0;
    for (const Scan& s : run.dataset.scans) {
      for (std::size_t i = 0; i < s.ranges.size(); ++i, ++total) {
        if (s.ranges[i] == 81.91F) {
          ++noReturn;
          QVERIFY(!s.valid(i));
        }
      }
    }
    QVERIFY(noReturn > total / 100 && noReturn < total / 10);
  }

  // Same seed → identical records; another seed → another run.
  void deterministicPerSeed() {
    const ScenarioRun a = makeScenarioRun("laser-variants", 2);
    const ScenarioRun b = makeScenarioRun("laser-variants", 2);
    const ScenarioRun c = makeScenarioRun("laser-variants", 4, false);
    QCOMPARE(a.dataset.scans.size(), b.dataset.scans.size());
    for (std::size_t k = 0; k < a.dataset.scans.size(); ++k) {
      QCOMPARE(a.dataset.scans[k].t, b.dataset.scans[k].t);
      QVERIFY(a.dataset.scans[k].ranges == b.dataset.scans[k].ranges);
      QVERIFY(*a.dataset.scans[k].odometry == *b.dataset.scans[k].odometry);
    }
    QCOMPARE(a.dataset.odometry.size(), b.dataset.odometry.size());
    for (std::size_t k = 0; k < a.dataset.odometry.size(); ++k) {
      QVERIFY(a.dataset.odometry[k].pose == b.dataset.odometry[k].pose);
    }
    QVERIFY(a.dataset.scans.size() != c.dataset.scans.size() ||
            !(*a.dataset.scans.back().odometry == *c.dataset.scans.back().odometry));
    // Time stamps are whole microseconds (they survive the text log exactly).
    for (const Scan& s : a.dataset.scans) QCOMPARE(std::round(s.t * 1e6) / 1e6, s.t);
  }
};

QTEST_GUILESS_MAIN(TestSimScenarios)
#include "test_sim_scenarios.moc"
