// The data locator honours PFSLAM_DATA and PFSLAM_REQUIRE_DATA.
#include <QtTest>

#include <cstdlib>
#include <fstream>

#include "common/data_locator.h"
#include "support/temp_dir.h"
#include "support/test_data.h"

class TestDataLocator : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    const char* d = std::getenv("PFSLAM_DATA");
    const char* r = std::getenv("PFSLAM_REQUIRE_DATA");
    savedData_ = d ? QByteArray(d) : QByteArray();
    savedRequire_ = r ? QByteArray(r) : QByteArray();
    hadData_ = d != nullptr;
    hadRequire_ = r != nullptr;
  }
  void cleanup() {
    if (hadData_) qputenv("PFSLAM_DATA", savedData_); else qunsetenv("PFSLAM_DATA");
    if (hadRequire_) qputenv("PFSLAM_REQUIRE_DATA", savedRequire_);
    else qunsetenv("PFSLAM_REQUIRE_DATA");
  }

  void honoursEnvironmentRoot() {
    pfslam::test::TempDir dir;
    std::ofstream(dir / "a.txt") << "x";
    qputenv("PFSLAM_DATA", QByteArray::fromStdString(dir.path().string()));
    QCOMPARE(QString::fromStdString(pfslam::dataRoot().string()),
             QString::fromStdString(dir.path().string()));
    auto found = pfslam::findDataFile("a.txt");
    QVERIFY(found.has_value());
    QCOMPARE(QString::fromStdString(found->string()),
             QString::fromStdString((dir / "a.txt").string()));
    QVERIFY(!pfslam::findDataFile("missing.bin").has_value());
  }

  void defaultRootIsSharedDataBesideProject() {
    qunsetenv("PFSLAM_DATA");
    const auto root = pfslam::dataRoot();
    QCOMPARE(QString::fromStdString(root.filename().string()), QString("data"));
    QCOMPARE(QString::fromStdString(root.parent_path().filename().string()), QString("shared"));
  }

  void requireFlag() {
    qputenv("PFSLAM_REQUIRE_DATA", "1");
    QVERIFY(pfslam::dataRequired());
    qputenv("PFSLAM_REQUIRE_DATA", "0");
    QVERIFY(!pfslam::dataRequired());
    qunsetenv("PFSLAM_REQUIRE_DATA");
    QVERIFY(!pfslam::dataRequired());
  }

  void missingMessageNamesFileAndRoot() {
    pfslam::test::TempDir dir;
    qputenv("PFSLAM_DATA", QByteArray::fromStdString(dir.path().string()));
    QString message;
    QVERIFY(!pfslam::test::locateData("carmen/none.clf", message).has_value());
    QVERIFY(message.contains("carmen/none.clf"));
    QVERIFY(message.contains(QString::fromStdString(dir.path().string())));
  }

  // The real data root, as the suites see it: the Intel log must be found in CI.
  void realDataPresent() {
    cleanup();
    PFSLAM_DATA_FILE(intel, "carmen/intel.clf.bz2");
    QVERIFY(std::filesystem::file_size(intel) > 1000);
  }

 private:
  QByteArray savedData_, savedRequire_;
  bool hadData_ = false, hadRequire_ = false;
};

QTEST_GUILESS_MAIN(TestDataLocator)
#include "test_data_locator.moc"
