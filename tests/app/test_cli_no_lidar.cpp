// `pfslam run` on a dataset without LiDAR (issue 15, defect 3): the shared ucsd_pr2
// folder holds encoders, IMU and Kinect stamps only. The run skips pf and rbpf with the
// reason on stderr, exits 0 and writes dead reckoning's trajectory (a pose every 0.1 s)
// and report; an explicit --engine pf alone is bad input (exit 2, the reason named).
#include <QProcess>
#include <QtTest>

#include <filesystem>

#include "io/tum_reader.h"
#include "support/temp_dir.h"
#include "support/test_data.h"

using namespace pfslam;

namespace {

struct Result {
  int code = -1;
  QString err;
};

Result runCli(const QStringList& args) {
  QProcess p;
  p.start(qEnvironmentVariable("PFSLAM_BINARY_DIR") + "/app/pfslam", args);
  if (!p.waitForFinished(300000)) return {};
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
          QString::fromUtf8(p.readAllStandardError())};
}

}  // namespace

class TestCliNoLidar : public QObject {
  Q_OBJECT
 private slots:
  void deadReckoningRunsAndTheFiltersAreSkipped() {
    PFSLAM_DATA_FILE(encoders, "ucsd_pr2/Encoders20.npz");
    const QString folder = QString::fromStdString(encoders.parent_path().string());
    test::TempDir out;
    const Result r =
        runCli({"run", folder, "--quiet", "--out", QString::fromStdString((out / "run").string())});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.err.contains("pf: no LiDAR stream in this dataset (skipped)"));
    QVERIFY(r.err.contains("rbpf: no LiDAR stream in this dataset (skipped)"));
    const auto dr = readTumTrajectory(out / "run" / "trajectory_dr.tum");
    QVERIFY2(dr.size() > 100, qPrintable(QString("%1 poses").arg(dr.size())));
    QVERIFY(dr.back().t - dr.front().t > 10.0);  // the whole drive, not one pose
    QVERIFY(!std::filesystem::exists(out / "run" / "trajectory_pf.tum"));
    QVERIFY(std::filesystem::exists(out / "run" / "report.json"));
    const Result pfOnly = runCli({"run", folder, "--quiet", "--engine", "pf", "--out",
                                  QString::fromStdString((out / "pf").string())});
    QCOMPARE(pfOnly.code, 2);
    QVERIFY(pfOnly.err.contains("no LiDAR stream in this dataset"));
  }
};

QTEST_GUILESS_MAIN(TestCliNoLidar)
#include "test_cli_no_lidar.moc"
