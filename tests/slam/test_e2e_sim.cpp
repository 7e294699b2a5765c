// End to end on the simulated demo world: the particle filter with the demo preset
// tracks the true path and maps the true walls.
#include <QtTest>

#include "eval/map_agreement.h"
#include "eval/trajectory_metrics.h"
#include "session_fixture.h"
#include "sim_fixture.h"
#include "slam/engine_factory.h"
#include "slam/run_session.h"

using namespace pfslam;

class TestE2eSim : public QObject {
  Q_OBJECT
 private slots:
  void particleFilterTracksTheTruePath() {
    const DatasetPtr d = test::shortSimRun(120.0, 3);
    QVERIFY(d->groundTruth.has_value());
    const SlamOptions o = loadSlamOptions(findPreset("demo"));
    const auto session = test::runEngines(d, o, {"pf", "dr"});
    QVERIFY(session->finished());
    const auto pf = session->engine(0).snapshot();
    const auto dr = session->engine(1).snapshot();
    const TrajectoryError pfError = compareTrajectories(pf->trajectory, d->groundTruth->poses);
    const TrajectoryError drError = compareTrajectories(dr->trajectory, d->groundTruth->poses);
    qInfo("ATE rmse: pf %.3f m, dr %.3f m over %zu poses", pfError.ateRmse, drError.ateRmse,
          pfError.pairs);
    QCOMPARE(pfError.pairs, d->scans.size());
    // Measured (seed 3, 120 s, demo preset, 2400 scans): PF ATE RMSE 0.047 m, DR 0.389 m
    // (0.110 m with the earlier preset: 100 particles, every beam).
    // The bound leaves about 2× margin for other seeds of the noise and compilers.
    QVERIFY2(pfError.ateRmse < 0.25, "particle filter ATE");
    QVERIFY2(pfError.ateRmse < drError.ateRmse, "better than dead reckoning");
    const MapAgreement m = compareMaps(*pf->grid, *d->groundTruth, pfError.alignment);
    qInfo("map: accuracy %.3f precision %.3f recall %.3f", m.accuracy, m.occupiedPrecision,
          m.occupiedRecall);
    // Measured: 0.955 of the known cells classified correctly (walls are thin in the
    // truth raster, so occupied recall is low, 0.19, and not asserted).
    QVERIFY(m.accuracy > 0.9);
  }
};

QTEST_GUILESS_MAIN(TestE2eSim)
#include "test_e2e_sim.moc"
