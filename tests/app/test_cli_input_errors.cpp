// Bad arguments to `pfslam run` and `pfslam eval` (issue 16, "smaller" failures): each is
// refused with exit 2 and a message naming the argument, before anything is computed or
// printed as a result.
#include <QtTest>
#include <fstream>

#include "cli_process.h"
#include "support/temp_dir.h"

using namespace pfslam;
using test::runCli;
using test::str;
namespace fs = std::filesystem;

namespace {

// A TUM trajectory of n poses 0.1 s apart along x.
void writeTum(const fs::path& p, int n, double t0 = 0.0) {
  std::ofstream out(p);
  for (int k = 0; k < n; ++k) out << t0 + 0.1 * k << ' ' << 0.05 * k << " 0 0 0 0 0 1\n";
}

}  // namespace

class TestCliInputErrors : public QObject {
  Q_OBJECT

 private slots:
  // Before: `--start inf` ran 0 scans and exited 0.
  void infiniteOrNegativeStartIsRefused() {
    test::TempDir tmp;
    PFSLAM_EXPECT_BAD_INPUT(
        runCli({"run", "demo", "--quiet", "--out", str(tmp / "out"), "--start", "inf"}),
        "--start inf", "finite");
    PFSLAM_EXPECT_BAD_INPUT(
        runCli({"run", "demo", "--quiet", "--out", str(tmp / "out"), "--start", "-1"}),
        "--start -1");
    PFSLAM_EXPECT_BAD_INPUT(runCli({"run", "demo", "--quiet", "--out", str(tmp / "out"), "--start",
                                    "20", "--end", "10"}),
                            "--start 20 --end 10", "start < end");
    QVERIFY(!fs::exists(tmp / "out"));
  }

  // Before: a start past the end of the demo (~150 s) ran 0 scans and exited 0.
  void startPastTheEndIsRefused() {
    test::TempDir tmp;
    PFSLAM_EXPECT_BAD_INPUT(
        runCli({"run", "demo", "--quiet", "--out", str(tmp / "out"), "--start", "100000"}),
        "time range 100000 to inf s", "holds none of the", "scans (they end at");
    QVERIFY(!fs::exists(tmp / "out"));
    // A window inside the run still runs (and writes the complete folder).
    const test::CliResult ok = runCli({"run", "demo", "--quiet", "--engine", "dr", "--out",
                                       str(tmp / "ok"), "--start", "10", "--end", "20"});
    QVERIFY2(ok.exitCode == 0, qPrintable(ok.errors));
    QVERIFY(fs::exists(tmp / "ok" / "report.json"));
  }

  // Before: "ATE rmse 0 m" on stdout, then exit 1 with no message.
  void evalWithAnEmptyReferenceIsRefused() {
    test::TempDir tmp;
    writeTum(tmp / "est.tum", 20);
    std::ofstream(tmp / "empty.tum") << "# timestamp x y z qx qy qz qw\n";
    PFSLAM_EXPECT_BAD_INPUT(
        runCli({"eval", str(tmp / "est.tum"), "--reference", str(tmp / "empty.tum")}), "empty.tum",
        "reference holds no pose");
    PFSLAM_EXPECT_BAD_INPUT(
        runCli({"eval", str(tmp / "empty.tum"), "--reference", str(tmp / "est.tum")}), "empty.tum",
        "trajectory holds no pose");
    // Poses that never meet in time: nothing to score.
    writeTum(tmp / "later.tum", 20, 1000.0);
    PFSLAM_EXPECT_BAD_INPUT(
        runCli({"eval", str(tmp / "est.tum"), "--reference", str(tmp / "later.tum")}),
        "no pose has a time stamp within --tolerance");
    // The same trajectory against itself scores 0 m with exit 0.
    const test::CliResult ok =
        runCli({"eval", str(tmp / "est.tum"), "--reference", str(tmp / "est.tum")});
    QVERIFY2(ok.exitCode == 0, qPrintable(ok.errors));
    QVERIFY2(ok.output.contains("pairs 20"), qPrintable(ok.output));
  }

  // Errors an override brings in name the argument, not the preset file.
  void setErrorsNameTheSetArgument() {
    test::TempDir tmp;
    const QStringList run = {"run", "demo", "--quiet", "--out", str(tmp / "out")};
    PFSLAM_EXPECT_BAD_INPUT(runCli(run + QStringList{"--set", "filter.particles=0"}),
                            "--set filter.particles=0");
    PFSLAM_EXPECT_BAD_INPUT(runCli(run + QStringList{"--set", "filter.nosuchkey=1"}),
                            "--set filter.nosuchkey=1", "nosuchkey");
    PFSLAM_EXPECT_BAD_INPUT(runCli(run + QStringList{"--set", "mapping.resolution=abc"}),
                            "--set mapping.resolution=abc");
    // Of several overrides, the bad one is named; the good ones are not blamed.
    const test::CliResult r =
        runCli(run + QStringList{"--set", "seed=3", "--set", "filter.particles=-5", "--set",
                                 "mapping.resolution=0.05"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.errors.contains("--set filter.particles=-5"), qPrintable(r.errors));
    QVERIFY2(!r.errors.contains("demo.json") && !r.errors.contains("--set seed=3") &&
                 !r.errors.contains("--set mapping.resolution"),
             qPrintable(r.errors));
    QVERIFY(!fs::exists(tmp / "out"));
  }
};

QTEST_GUILESS_MAIN(TestCliInputErrors)
#include "test_cli_input_errors.moc"
