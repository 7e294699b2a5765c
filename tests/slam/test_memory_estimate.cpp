// MemoryEstimate (core/slam/memory_estimate.h): the run's memory from options and
// dataset, the item (and option) that drives it, and the --max-memory size syntax.
#include <QtTest>

#include "common/error.h"
#include "slam/memory_estimate.h"

using namespace pfslam;

namespace {

// 100 scans of 181 beams, max range 30 m.
Dataset syntheticDataset() {
  Dataset d;
  for (int i = 0; i < 100; ++i) {
    Scan s;
    s.t = 0.1 * i;
    s.rangeMax = 30.0F;
    s.ranges.assign(181, 5.0F);
    d.scans.push_back(s);
  }
  return d;
}

}  // namespace

class TestMemoryEstimate : public QObject {
  Q_OBJECT

 private slots:
  void defaultRunIsSmall() {
    const MemoryEstimate e = estimateRunMemory(SlamOptions{}, {"pf", "dr"}, syntheticDataset());
    // 20 m / 0.05 m = 400² cells × 9 B (pf) + × 4 B (dr) = 2.08 MB.
    QVERIFY(e.totalBytes() > 2.08e6 && e.totalBytes() < 3e6);
    QCOMPARE(e.driving().option, std::string("mapping.resolution"));
  }

  void gridGrowsWithTheInverseSquareOfTheResolution() {
    SlamOptions o;
    const Dataset d = syntheticDataset();
    const double coarse = estimateRunMemory(o, {"pf"}, d).totalBytes();
    o.mapping.resolution = 0.002;  // 25× finer: 625× the cells, measured 2.0 GB peak
    const MemoryEstimate fine = estimateRunMemory(o, {"pf"}, d);
    QVERIFY(fine.totalBytes() > 500.0 * coarse);
    QVERIFY(fine.totalBytes() > 0.9e9);  // 10⁸ cells × 9 B
    QCOMPARE(fine.driving().option, std::string("mapping.resolution"));
    QVERIFY(fine.driving().what.find("10000 x 10000 cells") != std::string::npos);
  }

  void particlesDriveTheEstimateWhenTheyDominate() {
    SlamOptions o;
    o.filter.particles = 1000000000;  // beyond the hard bound; the estimate still holds
    const MemoryEstimate e = estimateRunMemory(o, {"pf"}, syntheticDataset());
    QCOMPARE(e.driving().option, std::string("filter.particles"));
    QCOMPARE(e.driving().bytes, 160e9);
    o.filter.particles = 100;
    o.rbpf.filter.particles = 10000;
    QCOMPARE(estimateRunMemory(o, {"rbpf"}, syntheticDataset()).driving().option,
             std::string("rbpf.filter.particles"));
  }

  void byteSizesParseAndFormat() {
    QCOMPARE(parseByteSize("4G", "--max-memory"), 4e9);
    QCOMPARE(parseByteSize("512M", "--max-memory"), 512e6);
    QCOMPARE(parseByteSize("2GiB", "--max-memory"), 2.0 * 1073741824.0);
    QCOMPARE(parseByteSize("1000", "--max-memory"), 1000.0);
    for (const char* bad : {"", "lots", "-1G", "4X", "0"}) {
      QVERIFY_THROWS_EXCEPTION(ConfigError, parseByteSize(bad, "--max-memory"));
    }
    QCOMPARE(formatBytes(2.05e9), std::string("2.0 GB"));
    QCOMPARE(formatBytes(340e6), std::string("340.0 MB"));
    QCOMPARE(formatBytes(12), std::string("12 B"));
    QVERIFY(defaultMemoryLimit() > 0.0);
  }
};

QTEST_APPLESS_MAIN(TestMemoryEstimate)
#include "test_memory_estimate.moc"
