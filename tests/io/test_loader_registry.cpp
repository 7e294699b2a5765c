// LoaderRegistry / openDataset: format detection by content and extension, the demo,
// and the dataset summary shared by `pfslam info` and the GUI.
#include <QtTest>

#include "datasets/open_dataset.h"
#include "io/dataset_summary.h"
#include "io_test_util.h"
#include "npz_test_writer.h"
#include "support/temp_dir.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

const char* kLog =
    "ODOM 0 0 0 0 0 0 10.0 h 0\nFLASER 2 1 2 0 0 0 0 0 0 10.5 h 0\n"
    "ODOM 1 0 0 0 0 0 11.0 h 0\nFLASER 2 1 80 0 0 0 1 0 0 11.5 h 0\nODOM 2 0 0 0 0 0 12.0 h 0\n";

}  // namespace

class TestLoaderRegistry : public QObject {
  Q_OBJECT
 private slots:
  void builtinsAreRegistered() {
    std::vector<std::string> names;
    for (const auto& l : builtinLoaders().loaders()) names.push_back(l->name());
    // The simulator is registered like the file loaders (datasets/open_dataset.h).
    QCOMPARE(names, (std::vector<std::string>{"carmen", "ece276a", "thor", "kaist", "sim"}));
    QVERIFY(builtinLoaders().byName("thor") != nullptr);
    QCOMPARE(builtinLoaders().find("demo:7"), builtinLoaders().byName("sim"));
    QCOMPARE(builtinLoaders().find("sim:fast-turns:2"), builtinLoaders().byName("sim"));
    // io's own registry holds only the file loaders.
    QCOMPARE(LoaderRegistry::withFileLoaders().loaders().size(), std::size_t{4});
    QVERIFY(LoaderRegistry::withFileLoaders().find("demo:7") == nullptr);
    QVERIFY(builtinLoaders().byName("nope") == nullptr);
  }
  void detectsByContentAndExtension() {
    TempDir tmp;
    writeText(tmp / "log.clf", kLog);
    writeText(tmp / "renamed.dat", kLog);  // no known extension: content decides
    writeText(tmp / "prose.clf", "not a log\n");
    writeNpz(tmp / "npz/Encoders3.npz", {{"x", npyScalar(1)}});
    writeText(tmp / "thor/train_joint1.mat", "x");
    writeText(tmp / "kaist/param/EncoderParameter.txt", "x");
    const auto found = [&](const std::filesystem::path& p) {
      const Loader* l = builtinLoaders().find(p.string());
      return l ? l->name() : std::string("none");
    };
    QCOMPARE(found(tmp / "log.clf"), std::string("carmen"));
    QCOMPARE(found(tmp / "renamed.dat"), std::string("carmen"));
    QVERIFY(builtinLoaders().byName("carmen")->canRead((tmp / "prose.clf").string()) <
            builtinLoaders().byName("carmen")->canRead((tmp / "log.clf").string()));
    QCOMPARE(found(tmp / "npz"), std::string("ece276a"));
    QCOMPARE(found(tmp / "npz/Encoders3.npz"), std::string("ece276a"));
    QCOMPARE(found(tmp / "thor"), std::string("thor"));
    QCOMPARE(found(tmp / "kaist"), std::string("kaist"));
    QCOMPARE(found(tmp / "missing.clf"), std::string("none"));
  }
  void demoDataset() {
    const Dataset d = openDataset("demo:3");
    QCOMPARE(d.format, std::string("sim"));
    QVERIFY(!d.scans.empty() && d.groundTruth.has_value());
    LoadOptions o;
    o.beamDecimation = 4;
    const Dataset e = openDataset("demo:3", o);
    QCOMPARE(e.scans[0].ranges.size(), (d.scans[0].ranges.size() + 3) / 4);
    PFSLAM_EXPECT_DATA_ERROR(openDataset("demo:x"), "demo:x", "unsigned integer");
  }
  void summaryOfASmallLog() {
    TempDir tmp;
    writeText(tmp / "s.clf", kLog);
    const DatasetSummary s = summarizeDataset(openDataset((tmp / "s.clf").string()));
    QCOMPARE(s.format, std::string("carmen"));
    QCOMPARE(s.streams.size(), std::size_t(2));
    QCOMPARE(s.streams[0].name, std::string("scans"));
    QCOMPARE(s.streams[0].count, std::size_t(2));
    QCOMPARE(s.streams[0].rateHz, 1.0);  // 2 scans 1 s apart
    QCOMPARE(s.streams[1].name, std::string("odometry"));
    QCOMPARE(s.streams[1].rateHz, 1.0);  // 3 records over 2 s
    QCOMPARE(s.endTime - s.startTime, 2.0);
    QVERIFY(s.lidar.has_value());
    QCOMPARE(s.lidar->beams, std::size_t(2));
    QCOMPARE(s.lidar->validFraction, 0.75);  // 80 m = no return
    QCOMPARE(s.lidar->rangeMax, 80.0);
    const nlohmann::json j = summaryJson(s);
    QCOMPARE(j["streams"][1]["count"].get<int>(), 3);
    QCOMPARE(j["calibration"]["motion source"].get<std::string>(), std::string("odometry"));
    const std::string text = summaryText(s);
    QVERIFY(text.find("scans") != std::string::npos && text.find("2 beams") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TestLoaderRegistry)
#include "test_loader_registry.moc"
