// Resource limits and output folders of `pfslam run` (issue 16's measured failures):
// sizes beyond the hard bounds or the --max-memory estimate are refused before anything
// is allocated, with the option that drives them (exit 2); an unusable --out is refused
// before the run; a complete run is not overwritten (nor mixed) without --force.
#include <QtTest>
#include <fstream>

#include "cli_process.h"
#include "common/run_folder.h"
#include "support/temp_dir.h"

using namespace pfslam;
using test::runCli;
using test::str;
namespace fs = std::filesystem;

class TestCliLimits : public QObject {
  Q_OBJECT

 private slots:
  // Before: grew ~100 MB/s until the OOM killer ended it (exit 137, no message).
  void billionParticlesAreRefused() {
    test::TempDir tmp;
    PFSLAM_EXPECT_REFUSED(runCli({"run", "demo", "--quiet", "--out", str(tmp / "out"), "--set",
                                  "filter.particles=1000000000"}),
                          "filter.particles", "[1, 100000]");
    QVERIFY(!fs::exists(tmp / "out"));
  }

  // Before: std::bad_alloc (exit 1) from OccupancyGrid's constructor.
  void tinyResolutionAndHugeGridsAreRefused() {
    test::TempDir tmp;
    PFSLAM_EXPECT_REFUSED(runCli({"run", "demo", "--quiet", "--out", str(tmp / "out"), "--set",
                                  "mapping.resolution=0.0001"}),
                          "mapping.resolution", "0.001");
    PFSLAM_EXPECT_REFUSED(runCli({"run", "demo", "--quiet", "--out", str(tmp / "out"), "--set",
                                  "mapping.initialSize=1e6"}),
                          "mapping.initialSize");
    QVERIFY(!fs::exists(tmp / "out"));
  }

  // Before: resolution 0.002 ran at 2.0 GB with no warning.
  void estimateBeyondMaxMemoryNamesTheDrivingOption() {
    test::TempDir tmp;
    PFSLAM_EXPECT_REFUSED(runCli({"run", "demo", "--quiet", "--out", str(tmp / "out"), "--set",
                                  "mapping.resolution=0.002", "--max-memory", "500M"}),  // ≈ 1.3 GB
                          "would need about", "--max-memory 500.0 MB", "mapping.resolution",
                          "grid");
    PFSLAM_EXPECT_REFUSED(
        runCli({"run", "demo", "--quiet", "--out", str(tmp / "out"), "--engine", "rbpf", "--set",
                "rbpf.filter.particles=10000", "--max-memory", "1G"}),
        "rbpf.filter.particles");
    PFSLAM_EXPECT_REFUSED(
        runCli({"run", "demo", "--out", str(tmp / "out"), "--max-memory", "lots"}),
        "--max-memory lots");
    QVERIFY(!fs::exists(tmp / "out"));
  }

  // Before: found only after the run (7.9 s of SLAM on ACES thrown away, exit 1).
  void unusableOutIsRefusedBeforeTheRun() {
    test::TempDir tmp;
    std::ofstream(tmp / "file") << "x";
    PFSLAM_EXPECT_REFUSED(runCli({"run", "demo", "--quiet", "--out", str(tmp / "file" / "run")}),
                          "cannot create the output folder");
    PFSLAM_EXPECT_REFUSED(runCli({"run", "demo", "--quiet", "--out", str(tmp / "file")}),
                          "not a folder");
  }

  // Before: `--engine dr` into a folder of an all-engines run mixed the two runs' files.
  void completeRunIsKeptWithoutForceAndReplacedWhole() {
    test::TempDir tmp;
    const QString out = str(tmp / "run");
    QCOMPARE(runCli({"run", "demo", "--quiet", "--end", "8", "--engine", "pf,dr", "--out", out})
                 .exitCode,
             0);
    QVERIFY(RunFolder::isComplete(tmp / "run"));
    QVERIFY(fs::exists(tmp / "run" / "trajectory_pf.tum"));
    PFSLAM_EXPECT_REFUSED(runCli({"run", "demo", "--quiet", "--engine", "dr", "--out", out}),
                          "complete run", "--force");
    QVERIFY(fs::exists(tmp / "run" / "trajectory_pf.tum"));
    QCOMPARE(
        runCli({"run", "demo", "--quiet", "--end", "8", "--engine", "dr", "--force", "--out", out})
            .exitCode,
        0);
    QVERIFY(RunFolder::isComplete(tmp / "run"));
    QVERIFY(fs::exists(tmp / "run" / "trajectory_dr.tum"));
    QVERIFY(!fs::exists(tmp / "run" / "trajectory_pf.tum"));
    for (const auto& e : fs::directory_iterator(tmp.path())) {
      QVERIFY2(e.path().filename() == "run", e.path().c_str());  // no staging left over
    }
  }
};

QTEST_GUILESS_MAIN(TestCliLimits)
#include "test_cli_limits.moc"
