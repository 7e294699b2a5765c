// End to end on the simulated demo world: the particle filter with the demo preset
// tracks the true path and maps the true walls. And on a big-loop stress scenario written
// as a CARMEN log and read back as `pfslam run` reads it: pf with the carmen preset closes
// the loop (relations of Kümmerle et al. 2009, sim/relations_sampler.h).
#include <QtTest>

#include "eval/map_agreement.h"
#include "eval/trajectory_metrics.h"
#include "scenario_fixture.h"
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
  void ece276aPresetHalvesTheDeadReckoningError() {
    // The README's example: the whole simulated route with the ece276a preset. Measured
    // (pf / dr ATE mean) before the preset's logOddsMiss went from 1.386 (= logOddsHit)
    // to 0.4: seed 1 0.306 / 0.275 m, the filter worse than no filter: one grazing or
    // noisy ray erased a pillar or a wall cell, and the map lost the features the
    // correlation holds on to. Measured with 0.4 (ATE rmse, pf / dr): seed 1 0.021 /
    // 0.312 m, seed 2 0.015 / 0.246 m, seed 3 0.017 / 0.366 m. Worlds 7 and 8 were never
    // tuned on (the preset was set on worlds 1-5); here 0.056 / 0.403 m and 0.030 /
    // 0.281 m. Of worlds 6-10 at filter seeds 1-5 (`pfslam sim --seed N`, `pfslam run
    // --seed S`: 25 runs, pf 0.014-0.099 m, dr 0.28-0.42 m) they are the two where pf
    // comes closest to the bound: world 7 at most 0.099 m (filter seed 1), world 8 0.082 m.
    const SlamOptions o = loadSlamOptions(findPreset("ece276a"));
    for (std::uint64_t seed : {1, 2, 3, 7, 8}) {
      sim::SimOptions so = sim::demoOptions(seed);
      so.renderImages = false;
      Dataset data = sim::simulate(so);
      data.rgbd.clear();
      const auto d = std::make_shared<const Dataset>(std::move(data));
      const auto session = test::runEngines(d, o, {"pf", "dr"});
      QVERIFY(session->finished());
      const TrajectoryError pf =
          compareTrajectories(session->engine(0).snapshot()->trajectory, d->groundTruth->poses);
      const TrajectoryError dr =
          compareTrajectories(session->engine(1).snapshot()->trajectory, d->groundTruth->poses);
      qInfo("seed %llu: ATE rmse pf %.3f m, dr %.3f m", static_cast<unsigned long long>(seed),
            pf.ateRmse, dr.ateRmse);
      // Old preset, in memory: seed 1 pf 0.293 m, dr 0.312 m. Now: see the line above.
      QVERIFY2(pf.ateRmse < 0.5 * dr.ateRmse, "pf at most half the dead-reckoning error");
    }
  }

  void particleFilterClosesTheBigLoop() {
    // big-loop world 8 (a held-out world of the stress scenarios), filter seed 1: the
    // robot comes back to the start of a 300-600 m loop with metres of odometry drift
    // (core/sim/README.md).
    const auto run = test::runScenarioLog("big-loop", 8, {"pf", "dr"}, 1);
    QVERIFY(run.session->finished());
    const RelationsError& pf = run.relations[0];
    const RelationsError& dr = run.relations[1];
    qInfo("relations: %zu; pf %.4f m %.3f deg; dr %.4f m %.3f deg", pf.scored, pf.translation.mean,
          pf.rotation.mean, dr.translation.mean, dr.rotation.mean);
    QCOMPARE(pf.unmatched, std::size_t{0});
    // Measured (carmen preset, correlation.wideRevisitDistance 20 m + wideOldMap): 0.0066
    // m. Without the loop closing (wideRevisitDistance 0, the preset before) the revisit
    // is matched locally and the loop closes 0.55 m off (the relations across it err 0.55
    // m instead of 0.004-0.02): 0.0337 m.
    QVERIFY2(pf.translation.mean < 0.02, "pf relations translation");
    QVERIFY2(pf.translation.mean < dr.translation.mean, "better than dead reckoning");
  }
};

QTEST_GUILESS_MAIN(TestE2eSim)
#include "test_e2e_sim.moc"
