// End to end on the first 2000 scans of the Intel Research Lab log (CARMEN): the rbpf
// engine with the carmen preset, scored by the relations of Kümmerle et al. 2009 that
// fall inside that span, beside dead reckoning.
#include <QtTest>

#include "carmen_fixture.h"
#include "slam/rbpf_engine.h"
#include "support/test_data.h"

using namespace pfslam;

class TestE2eRbpfIntel : public QObject {
  Q_OBJECT
 private slots:
  void first2000ScansBeatTheBound() {
    PFSLAM_DATA_FILE(log, "carmen/intel.clf.bz2");
    PFSLAM_DATA_FILE(relationsFile, "carmen/intel.relations");
    const auto run = test::runCarmenLog(log, relationsFile, 2000, {"rbpf", "dr"});
    QVERIFY(run.dataset->scans.size() > 2000);
    QCOMPARE(run.relations.size(), std::size_t{2});
    const auto& rbpf = run.relations[0];
    const auto& dr = run.relations[1];
    qInfo("relations in span: %zu; rbpf %.4f m %.3f deg; dr %.4f m %.3f deg", rbpf.scored,
          rbpf.translation.mean, rbpf.rotation.mean, dr.translation.mean, dr.rotation.mean);
    QCOMPARE(run.poses(0), std::size_t(2000));
    QVERIFY(rbpf.scored > 100);
    QCOMPARE(rbpf.scored, dr.scored);
    // Measured with the carmen preset (seed 1, 30 particles): 246 relations in the span;
    // rbpf 0.0186 m, 0.233° (0.0218 m, 0.267° before rbpf.adaptivePrior, which stays at
    // scale 1 here but for a few updates; 0.0204 m, 0.242° with rbpf.wideMatchBelow 0.5;
    // 0.0221 m, 0.255° before rbpf.pathAtMean); dead reckoning 0.1890 m, 3.942°. Bounds: ~2×
    // the measurement, and better than dead reckoning in rotation.
    QVERIFY2(rbpf.translation.mean < 0.04, "relations translation");
    QVERIFY2(rbpf.rotation.mean < 0.6, "relations rotation");
    QVERIFY2(rbpf.rotation.mean < dr.rotation.mean, "rotation better than dead reckoning");
    // Map memory: tiles held by all particles, each shared tile counted once.
    const auto* engine = dynamic_cast<const RbpfEngine*>(&run.session->engine(0));
    QVERIFY(engine);
    const double perParticle = static_cast<double>(engine->distinctTiles()) *
                               sizeof(TiledGrid::Tile) / engine->particles().size();
    std::size_t held = 0;
    for (const auto& p : engine->particles()) held += p.map.tileCount();
    qInfo("map tiles: %zu distinct, %zu held; %.2f MB per particle (unshared: %.2f MB)",
          engine->distinctTiles(), held, perParticle / 1e6,
          static_cast<double>(held) * sizeof(TiledGrid::Tile) / engine->particles().size() / 1e6);
    QVERIFY2(perParticle < 2e6, "at most 2 MB of map per particle");
    // Real odometry: the local match moves ~0.4 odometry σ from the prediction where the
    // scan pins the pose (measured 0.16 σ² averaged, the whole log), above the preset's
    // reference (0.04 σ²): the adaptive prior leaves the carmen preset's gain as it is,
    // and the run's totals (the report's "adaptivePrior") say so.
    const RbpfOptions preset = loadSlamOptions(findPreset("carmen")).rbpf;
    const EngineRunStats& totals = run.session->stats(0);
    qInfo("adaptive prior: scale %.2f, offsets %.4f σ²; scale above 1 at %zu of %zu updates",
          engine->priorScale(), engine->offsetVariance(), totals.priorGrownUpdates,
          totals.priorUpdates);
    QVERIFY(preset.adaptivePrior);
    QVERIFY(engine->offsetVariance() > preset.adaptivePriorReference);
    QCOMPARE(engine->priorScale(), 1.0);
    QCOMPARE(totals.priorUpdates + 1, totals.scanUpdates);  // all but the first scan's
    QCOMPARE(totals.offsetVariance, engine->offsetVariance());
    QVERIFY(totals.priorGrownUpdates < totals.priorUpdates / 20);  // under 5 % of updates
    QVERIFY(totals.priorScaleMean < 1.05);
  }
};

QTEST_GUILESS_MAIN(TestE2eRbpfIntel)
#include "test_e2e_rbpf_intel.moc"
