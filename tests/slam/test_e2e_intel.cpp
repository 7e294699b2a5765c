// End to end on the Intel Research Lab log (CARMEN) with the carmen preset, scored by the
// relations of Kümmerle et al. 2009: the first 1500 scans (dead reckoning and the
// particle filter, the relations inside that span) and the whole log (particle filter).
#include <QtTest>

#include "carmen_fixture.h"
#include "support/test_data.h"

using namespace pfslam;

class TestE2eIntel : public QObject {
  Q_OBJECT
 private slots:
  void first1500ScansBeatTheBound() {
    PFSLAM_DATA_FILE(log, "carmen/intel.clf.bz2");
    PFSLAM_DATA_FILE(relationsFile, "carmen/intel.relations");
    const auto run = test::runCarmenLog(log, relationsFile, 1500, {"pf", "dr"});
    QVERIFY(run.dataset->scans.size() > 1500);
    QCOMPARE(run.relations.size(), std::size_t{2});
    const auto& pf = run.relations[0];
    const auto& dr = run.relations[1];
    qInfo("relations in span: %zu; pf %.4f m %.3f deg; dr %.4f m %.3f deg", pf.scored,
          pf.translation.mean, pf.rotation.mean, dr.translation.mean, dr.rotation.mean);
    QCOMPARE(run.poses(0), std::size_t(1500));
    QVERIFY(pf.scored > 100);
    QCOMPARE(pf.scored, dr.scored);
    // Measured with the carmen preset (seed 1): 167 relations in the span; PF 0.0158 m,
    // 0.188°; dead reckoning 0.0199 m, 1.327°. These relations span at most a few
    // seconds, so the odometry is already good in translation; the filter must keep that
    // and remove most of the odometry's rotational error. Bounds: about 2× the measured
    // PF error, and better than dead reckoning in rotation.
    QVERIFY2(pf.translation.mean < 0.04, "relations translation");
    QVERIFY2(pf.rotation.mean < 0.6, "relations rotation");
    QVERIFY2(pf.rotation.mean < dr.rotation.mean, "rotation better than dead reckoning");
  }
  void wholeLogBeatsScanMatching() {
    // Issue #4: on the whole log (every scan and beam, 100 particles) the filter must beat
    // the scan matcher of Kümmerle et al. 2009 (Intel: 0.220 m mean relations error),
    // which needs its loop closures: half the relations (1214 of 2984) span > 10 s.
    PFSLAM_DATA_FILE(log, "carmen/intel.clf.bz2");
    PFSLAM_DATA_FILE(relationsFile, "carmen/intel.relations");
    const auto run = test::runCarmenLog(log, relationsFile, 0, {"pf"});
    QCOMPARE(run.relations.size(), std::size_t{1});
    const auto& pf = run.relations[0];
    qInfo("relations: %zu; pf %.4f m %.3f deg", pf.scored, pf.translation.mean, pf.rotation.mean);
    QCOMPARE(run.poses(0), run.dataset->scans.size());
    QVERIFY(pf.scored > 2900);
    // Measured with the carmen preset: 0.0444 m, 0.368° (seed 1; seeds 2–5: 0.041, 0.050,
    // 0.035, 0.036 m; seeds 6–10 up to 0.079 m; most of it in the relations between
    // revisits, which pf, without loop closing, leaves to its drift). Bound: half the
    // issue's 0.22 m, 1.4× the worst seed of 1–10.
    QVERIFY2(pf.translation.mean < 0.11, "relations translation (issue #4: < 0.22 m)");
    QVERIFY2(pf.rotation.mean < 1.0, "relations rotation");
  }
};

QTEST_GUILESS_MAIN(TestE2eIntel)
#include "test_e2e_intel.moc"
