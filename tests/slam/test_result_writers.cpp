// TUM trajectory and PGM/YAML map writers round trip; relations metric and ATE/RPE on
// hand-made trajectories with known answers.
#include <QtTest>

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "eval/relations.h"
#include "eval/trajectory_metrics.h"
#include "export/map_writer.h"
#include "export/tum_writer.h"
#include "io/tum_reader.h"
#include "support/temp_dir.h"

using namespace pfslam;

class TestResultWriters : public QObject {
  Q_OBJECT
 private slots:
  void tumRoundTripsBitForBit() {
    test::TempDir dir;
    const std::vector<TimedPose> poses{{1139.123456789012, {1.0 / 3.0, -2e-7, 3.0}},
                                       {1139.3, {12345.678901234, 0.1, -1.2345678901}}};
    writeTumTrajectory(dir / "t.tum", poses);
    const auto back = readTumTrajectory(dir / "t.tum");
    QCOMPARE(back.size(), poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      QCOMPARE(back[i].t, poses[i].t);
      QCOMPARE(back[i].pose.x, poses[i].pose.x);
      QVERIFY(std::abs(back[i].pose.theta - poses[i].pose.theta) < 1e-12);
    }
    std::ofstream(dir / "bad.tum") << "1 2 3\n";
    try {
      readTumTrajectory(dir / "bad.tum");
      QFAIL("no error");
    } catch (const DataError& e) {
      QVERIFY(std::string(e.what()).find("bad.tum:1") != std::string::npos);
    }
  }
  void mapWriterWritesMapServerFiles() {
    test::TempDir dir;
    GridImage g;
    g.width = 3;
    g.height = 2;
    g.resolution = 0.05;
    g.originX = -1.5;
    g.originY = 2.25;
    g.logOdds = {5.0F, 0.0F, -5.0F, 0.0F, 0.0F, 1.0F};  // row 0 (lowest y) first
    writeMap(dir / "map.pgm", dir / "map.yaml", g);
    const PgmImage im = readPgm(dir / "map.pgm");
    QCOMPARE(im.width, 3);
    QCOMPARE(im.height, 2);
    // PGM row 0 is the top of the map = grid row 1.
    QCOMPARE(int(im.pixels[3 + 0]), int(mapPixel(5.0F)));
    QCOMPARE(int(im.pixels[3 + 2]), int(mapPixel(-5.0F)));
    QCOMPARE(int(im.pixels[2]), int(mapPixel(1.0F)));
    QCOMPARE(int(mapPixel(0.0F)), 128);                      // p = 0.5 → 127.5 rounds up
    QVERIFY(mapPixel(5.0F) <= 2 && mapPixel(-5.0F) >= 253);  // occupied dark, free light
    std::ifstream yaml(dir / "map.yaml");
    std::stringstream text;
    text << yaml.rdbuf();
    const std::string y = text.str();
    QVERIFY(y.find("image: map.pgm") != std::string::npos);
    QVERIFY(y.find("resolution: 0.05") != std::string::npos);
    QVERIFY(y.find("origin: [-1.5, 2.25, 0.0]") != std::string::npos);
    QVERIFY(y.find("negate: 0") != std::string::npos);
    QVERIFY(y.find("occupied_thresh: 0.65") != std::string::npos);
    QVERIFY(y.find("free_thresh: 0.35") != std::string::npos);
  }
  void relationsMetricOnAHandMadeTrajectory() {
    // Estimate: straight line along x with 1 m steps, but the third pose is rotated
    // by 0.1 rad. Relations say every step is exactly (1, 0, 0).
    const std::vector<TimedPose> traj{{10.0, {0, 0, 0}}, {11.0, {1, 0, 0}}, {12.0, {2, 0, 0.1}}};
    std::vector<Relation> rel{{10.0, 11.0, {1, 0, 0}},
                              {11.0, 12.0, {1, 0, 0}},
                              {10.0, 11.0005, {1, 0.5, 0}},
                              {10.0, 99.0, {1, 0, 0}}};
    const RelationsError e = evaluateRelations(traj, rel, 1e-3);
    QCOMPARE(e.scored, std::size_t(3));
    QCOMPARE(e.unmatched, std::size_t(1));  // t = 99 has no pose
    // Errors: (0 m, 0°), (rotation 0.1 rad → translation |(1,0) − R(0.1)(1,0)|, 5.7296°),
    // (0.5 m, 0°). (p1⁻¹p2)·δ⁻¹ with p1⁻¹p2 = (1, 0, 0.1), δ = (1, 0, 0):
    const double t2 = std::hypot(1.0 - std::cos(0.1), -std::sin(0.1));
    QVERIFY(std::abs(e.translation.mean - (0.0 + t2 + 0.5) / 3.0) < 1e-9);
    QVERIFY(std::abs(e.rotation.mean - 5.729577951308232 / 3.0) < 1e-9);
    QVERIFY(std::abs(e.translationSquared.mean - (t2 * t2 + 0.25) / 3.0) < 1e-9);
    const double m = 5.729577951308232 / 3.0;
    QVERIFY(std::abs(e.rotation.std -
                     std::sqrt((2 * m * m + std::pow(5.729577951308232 - m, 2)) / 3.0)) < 1e-9);
  }
  void relationsFileParsesAndRejectsBadLines() {
    test::TempDir dir;
    std::ofstream(dir / "r.relations") << "# comment\n1.5 2.5 0.1 0.2 0 0 0 0.3\n";
    const auto r = readRelations(dir / "r.relations");
    QCOMPARE(r.size(), std::size_t(1));
    QCOMPARE(r[0].delta.theta, 0.3);
    std::ofstream(dir / "bad.relations") << "1.5 2.5 0.1\n";
    try {
      readRelations(dir / "bad.relations");
      QFAIL("no error");
    } catch (const DataError& e) {
      QVERIFY(std::string(e.what()).find("bad.relations:1") != std::string::npos);
    }
  }
  void ateAfterAlignmentOfARotatedCopyIsZero() {
    std::vector<TimedPose> ref, est;
    const Pose2 offset{3.0, -1.0, 0.7};
    for (int i = 0; i < 50; ++i) {
      const Pose2 p{std::cos(0.1 * i) * 2.0, std::sin(0.2 * i), 0.05 * i};
      ref.push_back({double(i), p});
      est.push_back({double(i), offset.inverse() * p});
    }
    TrajectoryError e = compareTrajectories(est, ref);
    QCOMPARE(e.pairs, std::size_t(50));
    QVERIFY(e.ateRmse < 1e-9);
    QVERIFY(e.rpeTransRmse < 1e-9);
    QVERIFY(std::abs(e.alignment.theta - 0.7) < 1e-9 && std::abs(e.alignment.x - 3.0) < 1e-9);
    // A constant 0.1 m offset in y on half the poses: ATE known after alignment is not
    // zero, RPE sees the two jumps.
    for (int i = 25; i < 50; ++i) est[i].pose = est[i].pose * Pose2{0.0, 0.1, 0.0};
    e = compareTrajectories(est, ref);
    QVERIFY(e.ateRmse > 0.01 && e.ateRmse < 0.1);
    QVERIFY(e.rpeTransRmse > 0.005);
  }
};

QTEST_GUILESS_MAIN(TestResultWriters)
#include "test_result_writers.moc"
