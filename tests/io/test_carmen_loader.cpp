// CARMEN loader: counts and values on the real Radish logs, exact values on written
// logs (plain, gzip, bzip2), options, and bad input naming file and line.
#include <QtTest>

#include <bzlib.h>
#include <zlib.h>

#include <cmath>
#include <numbers>

#include "datasets/open_dataset.h"
#include "io/carmen_loader.h"
#include "io_test_util.h"
#include "support/temp_dir.h"
#include "support/test_data.h"

using namespace pfslam;
using pfslam::test::writeText;

namespace {

const char* kSmallLog =
    "# CARMEN Logfile\n"
    "PARAM robot_frontlaser_offset 0.25 nohost 0\n"
    "ODOM 1.0 2.0 0.5 0.3 0.1 0.0 100.0 nohost 0.1\n"
    "FLASER 4 1.0 2.5 85.0 nan 1.0 2.0 0.5 1.1 2.1 0.6 100.05 nohost 0.2\n"
    "SYNC tag 100.07 nohost 0.25\n"
    "ODOM 1.5 2.0 0.5 0.3 0.1 0.0 100.1 nohost 0.3\n"
    "FLASER 4 3.0 3.0 3.0 3.0 1.5 2.0 0.5 1.6 2.1 0.7 100.15 nohost 0.4\n";

std::string gzipOf(const std::string& s) {
  uLongf n = compressBound(s.size()) + 32;
  std::string out(n, '\0');
  z_stream zs{};
  deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(s.data()));
  zs.avail_in = static_cast<uInt>(s.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

std::string bzip2Of(const std::string& s) {
  unsigned n = static_cast<unsigned>(s.size() * 2 + 1024);
  std::string out(n, '\0');
  BZ2_bzBuffToBuffCompress(out.data(), &n, const_cast<char*>(s.data()),
                           static_cast<unsigned>(s.size()), 9, 0, 0);
  out.resize(n);
  return out;
}

Dataset loadCarmen(const std::filesystem::path& p, const LoadOptions& o = {}) {
  return CarmenLoader().load(p.string(), o, {}, {});
}

}  // namespace

class TestCarmenLoader : public QObject {
  Q_OBJECT
 private slots:
  void intelCountsAndSpan() {
    PFSLAM_DATA_FILE(path, "carmen/intel.clf.bz2");
    const Dataset d = openDataset(path.string());
    QCOMPARE(d.format, std::string("carmen"));
    QCOMPARE(d.name, std::string("intel"));
    QCOMPARE(d.scans.size(), std::size_t(13631));
    QCOMPARE(d.odometry.size(), std::size_t(26915));
    for (const Scan& s : d.scans) QCOMPARE(s.ranges.size(), std::size_t(180));
    const double span = d.endTime() - d.startTime();
    QVERIFY2(std::abs(span - 2691.0) < 2.0, qPrintable(QString::number(span)));
    QCOMPARE(int(d.robot.motionSource), int(MotionSource::Odometry));
    QVERIFY(d.scans.front().odometry.has_value());
    // The Intel log's ipc time stamps glitch backwards: records are re-sorted.
    QVERIFY(std::is_sorted(d.scans.begin(), d.scans.end(),
                           [](const Scan& a, const Scan& b) { return a.t < b.t; }));
    QCOMPARE(d.metadata.at("carmen.reordered_scans"), std::string("631"));
    const Scan& s = d.scans.front();
    QVERIFY(std::abs(s.angleMin + std::numbers::pi / 2) < 1e-6);
    QVERIFY(std::abs(s.angleIncrement - std::numbers::pi / 180) < 1e-6);
    QCOMPARE(s.rangeMax, 80.0F);
    QCOMPARE(d.odometry.front().t, 976052857.337284);
    QCOMPARE(d.odometry.front().pose.theta, -0.002458);
  }
  void acesCounts() {
    PFSLAM_DATA_FILE(path, "carmen/aces.clf.bz2");
    const Dataset d = openDataset(path.string());
    QCOMPARE(d.scans.size(), std::size_t(7374));
    QCOMPARE(d.odometry.size(), std::size_t(7375));
    QVERIFY(std::abs((d.endTime() - d.startTime()) - 1366.0) < 2.0);
  }
  void mitCsailHas361BeamsAndNoOdom() {
    PFSLAM_DATA_FILE(path, "carmen/mit-csail.clf.bz2");
    const Dataset d = openDataset(path.string());
    QCOMPARE(d.scans.size(), std::size_t(1988));
    QVERIFY(d.odometry.empty());
    const Scan& s = d.scans.front();
    QCOMPARE(s.ranges.size(), std::size_t(361));
    QVERIFY(std::abs(s.angleIncrement - std::numbers::pi / 360) < 1e-6);  // 180/(361−1)°
    QVERIFY(std::abs(s.angle(360) - std::numbers::pi / 2) < 1e-5);
    QCOMPARE(s.ranges[0], 1.40F);
    QVERIFY(!s.valid(24));  // 81.91 = no return (≥ 80 m)
    QVERIFY(std::abs((d.endTime() - d.startTime()) - 424.0) < 2.0);
  }
  void smallLogExactValues() {
    pfslam::test::TempDir tmp;
    writeText(tmp / "small.clf", kSmallLog);
    const Dataset d = loadCarmen(tmp / "small.clf");
    QCOMPARE(d.scans.size(), std::size_t(2));
    QCOMPARE(d.odometry.size(), std::size_t(2));
    const Scan& s = d.scans[0];
    QCOMPARE(s.t, 100.05);
    QCOMPARE(s.ranges[1], 2.5F);
    QVERIFY(s.valid(0) && s.valid(1));
    QVERIFY(!s.valid(2));              // 85 ≥ 80 m: no return
    QVERIFY(std::isnan(s.ranges[3]));  // NaN kept, invalid
    QVERIFY(!s.valid(3));
    QCOMPARE(s.odometry->x, 1.1);
    QCOMPARE(s.odometry->theta, 0.6);
    QVERIFY(std::abs(s.angleIncrement - std::numbers::pi / 4) < 1e-6);  // 180° / 4
    QCOMPARE(d.odometry[1].pose.x, 1.5);
    QCOMPARE(d.odometry[0].tv, 0.3);
    QCOMPARE(d.robot.lidarToBody.translation().x(), 0.25);
    QCOMPARE(d.metadata.at("carmen.skipped_lines"), std::string("2"));  // comment + SYNC
  }
  void compressedVariantsGiveTheSameData() {
    pfslam::test::TempDir tmp;
    writeText(tmp / "a.clf.gz", gzipOf(kSmallLog));
    writeText(tmp / "a.clf.bz2", bzip2Of(kSmallLog));
    for (const char* name : {"a.clf.gz", "a.clf.bz2"}) {
      const Dataset d = openDataset((tmp / name).string());
      QCOMPARE(d.scans.size(), std::size_t(2));
      QCOMPARE(d.scans[1].ranges[0], 3.0F);
      QCOMPARE(d.name, std::string("a"));
    }
  }
  void robotLaser1CarriesGeometry() {
    pfslam::test::TempDir tmp;
    writeText(tmp / "r.log",
              "ROBOTLASER1 0 -1.5 3.0 1.0 30.0 0.01 0 4 1 2 3 40 0 0.2 0.0 0.0 0.0 0.0 0.0 "
              "0.1 0.2 0.0 0.0 0.0 50.0 host 1.0\n");
    const Dataset d = loadCarmen(tmp / "r.log");
    QCOMPARE(d.scans.size(), std::size_t(1));
    const Scan& s = d.scans[0];
    QCOMPARE(s.angleMin, -1.5F);
    QCOMPARE(s.angleIncrement, 1.0F);
    QCOMPARE(s.rangeMax, 30.0F);
    QVERIFY(!s.valid(3));  // 40 ≥ 30
    QVERIFY(std::abs(d.robot.lidarToBody.translation().x() - 0.2) < 1e-12);
  }
  void optionsOverrideFovRangeDecimationAndTime() {
    pfslam::test::TempDir tmp;
    writeText(tmp / "small.clf", kSmallLog);
    LoadOptions o;
    o.flaserFovDeg = 90.0;
    o.maxRange = 2.0;
    o.beamDecimation = 2;
    o.timeEnd = 0.07;  // seconds after the first record (100.0)
    const Dataset d = loadCarmen(tmp / "small.clf", o);
    QCOMPARE(d.scans.size(), std::size_t(1));
    QCOMPARE(d.odometry.size(), std::size_t(1));
    const Scan& s = d.scans[0];
    QCOMPARE(s.ranges.size(), std::size_t(2));
    QCOMPARE(s.ranges[1], 85.0F);
    QVERIFY(std::abs(s.angleMin + std::numbers::pi / 4) < 1e-6);
    QVERIFY(std::abs(s.angleIncrement - std::numbers::pi / 4) < 1e-6);  // (90°/4)·2
    QVERIFY(s.valid(0));                                                // 1.0 < 2.0
    o = {};
    o.beamDecimation = 0;
    PFSLAM_EXPECT_DATA_ERROR(loadCarmen(tmp / "small.clf", o), "beam decimation");
  }
  void badInputNamesFileAndLine() {
    pfslam::test::TempDir tmp;
    const auto bad = [&](const std::string& line, std::initializer_list<const char*> frags) {
      const auto p = tmp / "bad.clf";
      writeText(p, std::string("ODOM 0 0 0 0 0 0 1.0 h 0\n") + line + "\n");
      const std::string msg = pfslam::test::dataErrorOf([&] { loadCarmen(p); });
      QVERIFY2(msg.find("bad.clf:2") != std::string::npos, msg.c_str());
      for (const char* f : frags) QVERIFY2(msg.find(f) != std::string::npos, msg.c_str());
    };
    bad("FLASER 3 1.0 x 2.0 0 0 0 0 0 0 2.0 h 0", {"FLASER", "not a number", "'x'"});
    bad("FLASER 3 1.0 -2.0 2.0 0 0 0 0 0 0 2.0 h 0", {"beam 1", "negative"});
    bad("FLASER 3 1.0 -inf 2.0 0 0 0 0 0 0 2.0 h 0", {"negative"});
    bad("FLASER 4 1.0 1.0 2.0 0 0 0 0 0 0 2.0 h 0", {"ipc_timestamp", "'h'"});  // count mismatch
    bad("FLASER 2.5 1.0 1.0 0 0 0 0 0 0 2.0 h 0", {"num_readings"});
    bad("ODOM 0 0 nan 0 0 0 2.0 h 0", {"theta", "finite"});
    bad("ODOM 0 0 0 0 0 0", {"missing field", "ipc_timestamp"});
    bad("PARAM", {"param_name"});
    bad("ODOM 0 0 0 0 0 0 -5.0 h 0", {"ODOM", "runs back", "non-decreasing"});
  }
  void truncatedFilesAreErrors() {
    pfslam::test::TempDir tmp;
    const std::string full(kSmallLog);
    // Cuts inside the last FLASER line (ranges, pose, time stamp, host name).
    const std::size_t lastLine = full.rfind("FLASER");
    for (std::size_t cut : {lastLine + 12, lastLine + 30, lastLine + 45, lastLine + 57}) {
      writeText(tmp / "t.clf", full.substr(0, cut));
      PFSLAM_EXPECT_DATA_ERROR(loadCarmen(tmp / "t.clf"), "t.clf:7", "FLASER");
    }
    const std::string bz = bzip2Of(full);
    for (std::size_t cut : {std::size_t(3), bz.size() / 2, bz.size() - 4}) {
      writeText(tmp / "t.clf.bz2", bz.substr(0, cut));
      PFSLAM_EXPECT_DATA_ERROR(loadCarmen(tmp / "t.clf.bz2"), "t.clf.bz2", "bzip2");
    }
    const std::string gz = gzipOf(full);
    for (std::size_t cut : {std::size_t(12), gz.size() / 2, gz.size() - 3}) {
      writeText(tmp / "t.clf.gz", gz.substr(0, cut));
      PFSLAM_EXPECT_DATA_ERROR(loadCarmen(tmp / "t.clf.gz"), "t.clf.gz", "gzip");
    }
  }
  void missingAndForeignFiles() {
    pfslam::test::TempDir tmp;
    PFSLAM_EXPECT_DATA_ERROR(openDataset((tmp / "none.clf").string()), "none.clf", "not found");
    PFSLAM_EXPECT_DATA_ERROR(loadCarmen(tmp / "none.clf"), "none.clf", "no such file");
    writeText(tmp / "notes.txt", "hello world\n");
    PFSLAM_EXPECT_DATA_ERROR(openDataset((tmp / "notes.txt").string()), "notes.txt", "no loader");
    writeText(tmp / "empty.clf", "# only a comment\n");
    PFSLAM_EXPECT_DATA_ERROR(loadCarmen(tmp / "empty.clf"), "empty.clf", "no ODOM");
  }
  void cancellation() {
    PFSLAM_DATA_FILE(path, "carmen/aces.clf.bz2");
    std::stop_source stop;
    stop.request_stop();
    QVERIFY_THROWS_EXCEPTION(Cancelled,
                             CarmenLoader().load(path.string(), {}, {}, stop.get_token()));
  }
};

QTEST_GUILESS_MAIN(TestCarmenLoader)
#include "test_carmen_loader.moc"
