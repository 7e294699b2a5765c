// Atomic writes leave the old file intact when writing fails.
#include <QtTest>

#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "support/temp_dir.h"

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

class TestAtomicFile : public QObject {
  Q_OBJECT
 private slots:
  void writesAndReplaces() {
    pfslam::test::TempDir dir;
    const auto target = dir / "sub" / "map.yaml";
    pfslam::writeFileAtomically(target, std::string_view("first"));
    QCOMPARE(QString::fromStdString(slurp(target)), QString("first"));
    pfslam::writeFileAtomically(target, std::string_view("second"));
    QCOMPARE(QString::fromStdString(slurp(target)), QString("second"));
  }
  void failureKeepsPreviousContentAndNoTemporary() {
    pfslam::test::TempDir dir;
    const auto target = dir / "report.json";
    pfslam::writeFileAtomically(target, std::string_view("good"));
    bool threw = false;
    try {
      pfslam::writeFileAtomically(target, [](std::ostream& out) {
        out << "partial";
        throw pfslam::Error("boom");
      });
    } catch (const pfslam::Error&) {
      threw = true;
    }
    QVERIFY(threw);
    QCOMPARE(QString::fromStdString(slurp(target)), QString("good"));
    int files = 0;
    for (auto& e : std::filesystem::directory_iterator(dir.path())) { (void)e; ++files; }
    QCOMPARE(files, 1);
  }
};

QTEST_GUILESS_MAIN(TestAtomicFile)
#include "test_atomic_file.moc"
