// End to end on the simulated demo world: the rbpf engine with the demo preset drives the
// demo's corridor loops and closes them; its ATE against the true path is bounded and
// below dead reckoning's. And on the fast-turns stress scenario, written as a CARMEN log
// and read back as `pfslam run` reads it: rbpf with the carmen preset follows the in-place
// turns (relations of Kümmerle et al. 2009, sim/relations_sampler.h).
#include <QtTest>

#include "eval/trajectory_metrics.h"
#include "scenario_fixture.h"
#include "session_fixture.h"
#include "sim_fixture.h"
#include "slam/engine_factory.h"
#include "slam/rbpf_engine.h"
#include "slam/run_report.h"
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

  void followsFastInPlaceTurns() {
    // fast-turns world 1 at filter seed 2: turns of 90-180 deg/s, odometry heading off
    // the truth by 10-20 deg between two updates.
    const auto run = test::runScenarioLog("fast-turns", 1, {"rbpf", "dr"}, 2);
    QVERIFY(run.session->finished());
    const RelationsError& rbpf = run.relations[0];
    const RelationsError& dr = run.relations[1];
    qInfo("relations: %zu; rbpf %.4f m %.3f deg; dr %.4f m %.3f deg", rbpf.scored,
          rbpf.translation.mean, rbpf.rotation.mean, dr.translation.mean, dr.rotation.mean);
    QCOMPARE(rbpf.unmatched, std::size_t{0});
    // Measured (carmen preset, rbpf.wideMatchBelow 0.7): 0.0131 m (0.0152 before
    // rbpf.adaptivePrior), dead reckoning 0.626 m.
    // With wideMatchBelow 0.5 (the preset before) the local match settles 6 deg and 0.2 m
    // off at the turn of t = 1067 s with 55 % of the endpoints explained, the wide search
    // is not asked, and the run scores 0.487 m. Bound: the 0.05 m per scenario.
    QVERIFY2(rbpf.translation.mean < 0.05, "rbpf relations translation");
    QVERIFY2(rbpf.translation.mean < dr.translation.mean, "better than dead reckoning");
  }
  void keepsTheGrazedWallsOfALongCorridor() {
    // long-corridor world 2 at filter seed 3: a ring of 114 m corridors with a door or
    // alcove every 10-20 m, odometry 3.0 % short. With the carmen preset's
    // rbpf.mapping.hitGuardCells (6) the 114 m side comes out 0.4 m long; measured 0.0274 m,
    // dead reckoning 0.0941 m. With 0 (the preset before) the rays grazing the side walls
    // erase them just before their far endpoints, the walls are then mapped only ahead of
    // the newest endpoints, every match pulls the pose back along the corridor, the side
    // comes out 2.8 m short, and the relations of the revisit at the run's end are 2.2 m
    // off: 0.131 m, worse than dead reckoning.
    // The adaptive odometry prior (the next test) also keeps this corridor's length: with it
    // the run scores 0.0288 m with the guard and 0.0307 m without. So both runs here go
    // without it, to show what the guard does on its own.
    const auto noAdaptivePrior = [](SlamOptions& o) { o.rbpf.adaptivePrior = false; };
    const auto guarded =
        test::runScenarioLog("long-corridor", 2, {"rbpf", "dr"}, 3, noAdaptivePrior);
    const auto unguarded =
        test::runScenarioLog("long-corridor", 2, {"rbpf"}, 3, [&](SlamOptions& o) {
          noAdaptivePrior(o);
          o.rbpf.mapping.hitGuardCells = 0;
        });
    QVERIFY(guarded.session->finished() && unguarded.session->finished());
    const double with = guarded.relations[0].translation.mean;
    const double dr = guarded.relations[1].translation.mean;
    const double without = unguarded.relations[0].translation.mean;
    qInfo("relations: rbpf %.4f m (guard %d), %.4f m (no guard); dr %.4f m", with,
          loadSlamOptions(findPreset("carmen")).rbpf.mapping.hitGuardCells, without, dr);
    QVERIFY2(with < 0.05, "the issue's 0.05 m per scenario");
    QVERIFY2(with < dr, "better than dead reckoning");
    QVERIFY2(without > 2.0 * with, "the guard is what keeps the corridor's length");
  }
  void trustsOdometryWhereItProvesBetterThanItsModel() {
    // long-corridor world 1 at filter seed 3: 60-150 m corridors with a door or alcove
    // every 10-20 m. Across the corridor the scan pins the pose, and there the local
    // match moves only ~0.1 odometry σ from the prediction (the simulator's odometry is
    // better than the carmen preset's model; Intel's moves ~0.4 σ), so with
    // rbpf.adaptivePrior the match's odometry prior grows to its bound (2×) and most of the
    // along-corridor jitter of consecutive updates goes. Measured: 0.0304 m with it, dead
    // reckoning 0.0420 m; without it 0.0539 m (its short relations 0.030 m, dead
    // reckoning's 0.008).
    const auto adaptive = test::runScenarioLog("long-corridor", 1, {"rbpf", "dr"}, 3,
                                               [](SlamOptions& o) { o.rbpf.adaptivePrior = true; });
    const auto fixed = test::runScenarioLog("long-corridor", 1, {"rbpf"}, 3,
                                            [](SlamOptions& o) { o.rbpf.adaptivePrior = false; });
    QVERIFY(adaptive.session->finished() && fixed.session->finished());
    const double with = adaptive.relations[0].translation.mean;
    const double dr = adaptive.relations[1].translation.mean;
    const double without = fixed.relations[0].translation.mean;
    const auto* engine = dynamic_cast<const RbpfEngine*>(&adaptive.session->engine(0));
    QVERIFY(engine);
    qInfo(
        "relations: rbpf %.4f m (adaptive prior, scale %.2f, offsets %.4f σ²), %.4f m (fixed); "
        "dr %.4f m",
        with, engine->priorScale(), engine->offsetVariance(), without, dr);
    const SlamOptions preset = loadSlamOptions(findPreset("carmen"));
    const double bound = preset.rbpf.adaptivePriorMax;
    QCOMPARE(engine->priorScale(), bound);
    // The run's totals and report show it: the scale reached its bound, at most updates.
    const EngineRunStats& totals = adaptive.session->stats(0);
    qInfo("scale above 1 at %zu of %zu updates, mean %.3f", totals.priorGrownUpdates,
          totals.priorUpdates, totals.priorScaleMean);
    QCOMPARE(totals.priorUpdates + 1, totals.scanUpdates);  // all but the first scan's
    QCOMPARE(totals.priorScaleMax, bound);
    QVERIFY(totals.priorGrownUpdates > totals.priorUpdates / 2);
    const nlohmann::json report = buildRunReport(*adaptive.session, preset, "carmen", nullptr);
    QCOMPARE(report["engines"][0]["adaptivePrior"]["scaleMax"].get<double>(), bound);
    QVERIFY(!buildRunReport(*fixed.session, preset, "carmen", nullptr)["engines"][0].contains(
        "adaptivePrior"));
    QCOMPARE(fixed.session->stats(0).priorUpdates, std::size_t{0});
    QVERIFY2(with < 0.05, "the issue's 0.05 m per scenario");
    QVERIFY2(with < dr, "better than dead reckoning");
    QVERIFY2(without > 1.5 * with, "the adaptive prior is what removes the jitter");
  }
};

QTEST_GUILESS_MAIN(TestE2eRbpfSim)
#include "test_e2e_rbpf_sim.moc"
