// readSimGroundTruth (core/io/ground_truth_reader.h): a sim folder's groundtruth.json is
// absent (no ground truth), or read, or refused with a DataError naming the file.
#include <QtTest>

#include "io/ground_truth_reader.h"
#include "io_test_util.h"
#include "support/temp_dir.h"

using namespace pfslam;

class TestGroundTruthReader : public QObject {
  Q_OBJECT
 private slots:
  void absentFileIsNoGroundTruth() {
    test::TempDir tmp;
    QVERIFY(!readSimGroundTruth(tmp.path()).has_value());
  }
  // fuzz_ground_truth's crash input, rebuilt: a folder named groundtruth.json. Before:
  // the stream opened, its first read threw std::ios_base::failure (EISDIR), which no
  // caller catches (std::terminate); after: a DataError naming it.
  void folderInPlaceOfTheFileIsRefused() {
    test::TempDir tmp;
    std::filesystem::create_directory(tmp.path() / "groundtruth.json");
    PFSLAM_EXPECT_DATA_ERROR(readSimGroundTruth(tmp.path()), "groundtruth.json",
                             "not a regular file");
  }
  void badJsonAndWrongFormatAreRefused() {
    test::TempDir tmp;
    test::writeText(tmp.path() / "groundtruth.json", "{\"format\": ");
    PFSLAM_EXPECT_DATA_ERROR(readSimGroundTruth(tmp.path()), "groundtruth.json", "not valid JSON");
    test::writeText(tmp.path() / "groundtruth.json", "{\"format\": \"other\", \"version\": 1}");
    PFSLAM_EXPECT_DATA_ERROR(readSimGroundTruth(tmp.path()), "groundtruth.json",
                             "expected format 'pfslam-sim-groundtruth' version 1");
  }
};

QTEST_APPLESS_MAIN(TestGroundTruthReader)
#include "test_ground_truth_reader.moc"
