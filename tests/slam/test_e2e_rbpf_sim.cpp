// End to end on the simulated demo world: the rbpf engine with the demo preset drives the
// demo's corridor loops and closes them; its ATE against the true path is bounded and
// below dead reckoning's.
#include <QtTest>

#include "eval/trajectory_metrics.h"
#include "session_fixture.h"
#include "sim_fixture.h"
#include "slam/engine_factory.h"
#include "slam/run_session.h"

using namespace pfslam;

class TestE2eRbpfSim : public QObject {
  Q_OBJECT
 private slots:
  void closesTheDemoLoops() {
    const DatasetPtr d = test::shortSimRun(120.0, 3);
    QVERIFY(d->groundTruth.has_value());
    const SlamOptions o = loadSlamOptions(findPreset("demo"));
    const auto session = test::runEngines(d, o, {"rbpf", "dr"});
    QVERIFY(session->finished());
    const auto rbpf = session->engine(0).snapshot();
    const auto dr = session->engine(1).snapshot();
    const TrajectoryError e = compareTrajectories(rbpf->trajectory, d->groundTruth->poses);
    const TrajectoryError drError = compareTrajectories(dr->trajectory, d->groundTruth->poses);
    qInfo("ATE rmse: rbpf %.3f m, dr %.3f m over %zu poses", e.ateRmse, drError.ateRmse, e.pairs);
    QCOMPARE(e.pairs, d->scans.size());
    // Measured (seed 3, 120 s, demo preset: 30 particles, 180 beams): ATE RMSE 0.027 m,
    // dead reckoning 0.389 m, the pf engine 0.047 m. Without closing the loops the error
    // would grow like dead reckoning's; 0.08 m (3× the measurement, ~1.5 cells) leaves room
    // for other noise seeds and compilers while still failing a filter that loses the loop.
    QVERIFY2(e.ateRmse < 0.08, "rbpf ATE");
    QVERIFY2(e.ateRmse < drError.ateRmse, "better than dead reckoning");
  }
};

QTEST_GUILESS_MAIN(TestE2eRbpfSim)
#include "test_e2e_rbpf_sim.moc"
