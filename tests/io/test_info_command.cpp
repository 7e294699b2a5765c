// `pfslam info`: runs the built binary ($PFSLAM_BINARY_DIR/app/pfslam) on good and bad
// datasets; bad input must exit 2 with a message naming the file.
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>

#include "io_test_util.h"
#include "npz_test_writer.h"
#include "support/temp_dir.h"
#include "support/test_data.h"

using namespace pfslam::test;

namespace {

struct Result {
  int exitCode = -1;
  QString out, err;
};

Result runInfo(const QStringList& args) {
  QProcess p;
  p.start(qEnvironmentVariable("PFSLAM_BINARY_DIR") + "/app/pfslam", QStringList{"info"} + args);
  p.waitForFinished(120000);
  return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
          QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

}  // namespace

class TestInfoCommand : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY(qEnvironmentVariableIsSet("PFSLAM_BINARY_DIR")); }
  void realIntelText() {
    PFSLAM_DATA_FILE(path, "carmen/intel.clf.bz2");
    const Result r = runInfo({QString::fromStdString(path.string())});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("format   carmen"));
    QVERIFY(r.out.contains("13631"));
    QVERIFY(r.out.contains("180 beams"));
  }
  void jsonOutput() {
    TempDir tmp;
    writeText(tmp / "s.clf",
              "FLASER 2 1 2 0 0 0 0 0 0 10.5 h 0\nFLASER 2 1 2 0 0 0 0 0 0 11.0 h 0\n");
    const Result r = runInfo({QString::fromStdString((tmp / "s.clf").string()), "--json"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject j = QJsonDocument::fromJson(r.out.toUtf8()).object();
    QCOMPARE(j["format"].toString(), QString("carmen"));
    QCOMPARE(j["lidar"].toObject()["beams"].toInt(), 2);
    QCOMPARE(j["end_time"].toDouble() - j["start_time"].toDouble(), 0.5);
  }
  void badInputExitsTwo() {
    TempDir tmp;
    writeText(tmp / "trunc.clf", "FLASER 3 1.0 2.0");
    writeText(tmp / "nan.clf", "ODOM 0 0 nan 0 0 0 1 h 0\n");
    writeNpz(tmp / "npz/Encoders1.npz",
             {{"counts", npy<double>("<f8", {4, 1}, {1, 2, 3, 4})}, {"time_stamps", npyScalar(1)}});
    writeText(tmp / "thor/train_lidar2.mat", std::string(200, 'x'));
    writeText(tmp / "prose.txt", "hello\n");
    const std::vector<std::pair<std::string, QString>> cases = {
        {(tmp / "absent.clf").string(), "absent.clf"},
        {(tmp / "trunc.clf").string(), "trunc.clf:1"},
        {(tmp / "nan.clf").string(), "nan.clf:1"},
        {(tmp / "npz").string(), "Encoders1.npz"},
        {(tmp / "thor").string(), "train_lidar2.mat"},
        {(tmp / "prose.txt").string(), "no loader"},
        {"demo:abc", "demo:abc"}};
    for (const auto& [arg, fragment] : cases) {
      const Result r = runInfo({QString::fromStdString(arg)});
      QVERIFY2(r.exitCode == 2,
               qPrintable(QString::fromStdString(arg) + " exit " + QString::number(r.exitCode)));
      QVERIFY2(r.err.contains(fragment), qPrintable(r.err));
      QVERIFY2(r.err.startsWith("pfslam: error:"), qPrintable(r.err));
    }
    QCOMPARE(runInfo({}).exitCode, 2);  // PATH is required
  }
};

QTEST_GUILESS_MAIN(TestInfoCommand)
#include "test_info_command.moc"
