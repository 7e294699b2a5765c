// npy header parser and npz reader: real arrays of the ECE276A run, every supported
// dtype and byte order on written files, and malformed/truncated input.
#include <QtTest>

#include <cstdint>
#include <cstring>

#include "io/npy_array.h"
#include "io/npz_reader.h"
#include "io_test_util.h"
#include "npz_test_writer.h"
#include "support/temp_dir.h"
#include "support/test_data.h"

using namespace pfslam;
using namespace pfslam::test;

class TestNpzReader : public QObject {
  Q_OBJECT
 private slots:
  void realEncodersAreFortranInt16() {
    PFSLAM_DATA_FILE(path, "ucsd_pr2/Encoders20.npz");
    const NpzReader npz(path);
    QCOMPARE(npz.names(), (std::vector<std::string>{"counts", "time_stamps"}));
    const NpyArray c = npz.read("counts");
    QCOMPARE(int(c.type()), int(NpyType::Int16));
    QVERIFY(c.header().fortranOrder);
    QCOMPARE(c.shape(), (std::vector<std::size_t>{4, 4956}));
    const NpyArray t = npz.read("time_stamps");
    QCOMPARE(t.shape(), (std::vector<std::size_t>{4956}));
    const std::vector<double> ts = t.toDouble();
    const double rate = (ts.size() - 1) / (ts.back() - ts.front());
    QVERIFY2(std::abs(rate - 40.0) < 1.0, qPrintable(QString::number(rate)));
  }
  void realTestRangesNpy() {
    PFSLAM_DATA_FILE(path, "ucsd_pr2/test_ranges.npy");
    const NpyArray a = readNpyFile(path);
    QCOMPARE(a.header().descr, std::string("<f8"));
    QCOMPARE(a.shape(), (std::vector<std::size_t>{1081}));
    const std::vector<double> r = a.toDouble();
    const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
    QVERIFY(*lo >= 0.0 && *hi <= 60.0 && *hi > 1.0);  // Hokuyo UTM-30LX ranges, metres
  }
  void fortranAndCOrderGiveTheSameMatrix() {
    TempDir tmp;
    // Matrix [[1 2 3] [4 5 6]]: C order 1 2 3 4 5 6, Fortran order 1 4 2 5 3 6.
    writeNpz(tmp / "m.npz", {{"c", npy<std::int32_t>("<i4", {2, 3}, {1, 2, 3, 4, 5, 6})},
                             {"f", npy<std::int32_t>("<i4", {2, 3}, {1, 4, 2, 5, 3, 6}, true)}});
    const NpzReader npz(tmp / "m.npz");
    const std::vector<double> expect{1, 2, 3, 4, 5, 6};
    QCOMPARE(npz.read("c").toDouble(), expect);
    QCOMPARE(npz.read("f").toDouble(), expect);
  }
  // Fortran-order arrays come back in C order whatever their shape: a matrix larger than
  // the transpose tile, a 3-D array, and shapes with unit dimensions.
  void fortranArraysOfAnyShape() {
    TempDir tmp;
    const std::size_t rows = 45, cols = 70;
    std::vector<double> cOrder(rows * cols), fOrder(rows * cols);
    for (std::size_t i = 0; i < rows; ++i) {
      for (std::size_t j = 0; j < cols; ++j) {
        cOrder[i * cols + j] = 1000.0 * i + j;
        fOrder[j * rows + i] = 1000.0 * i + j;
      }
    }
    // 3-D (2, 3, 4): element (i, j, k) = 100i + 10j + k; Fortran index i + 2j + 6k.
    std::vector<std::int16_t> f3(24), c3(24);
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < 4; ++k) {
          const auto v = static_cast<std::int16_t>(100 * i + 10 * j + k);
          f3[i + 2 * j + 6 * k] = v;
          c3[(i * 3 + j) * 4 + k] = v;
        }
      }
    }
    writeNpz(tmp / "f.npz", {{"m", npy<double>("<f8", {rows, cols}, fOrder, true)},
                             {"mf", npy<float>("<f4", {3, 2}, {1, 3, 5, 2, 4, 6}, true)},
                             {"t", npy<std::int16_t>("<i2", {2, 3, 4}, f3, true)},
                             {"row", npy<double>("<f8", {1, 3}, {7, 8, 9}, true)},
                             {"col", npy<double>("<f8", {3, 1, 1}, {7, 8, 9}, true)},
                             {"empty", npy<double>("<f8", {0, 3}, {}, true)}});
    const NpzReader npz(tmp / "f.npz");
    QCOMPARE(npz.read("m").toDouble(), cOrder);
    QCOMPARE(npz.read("mf").toFloat(), (std::vector<float>{1, 2, 3, 4, 5, 6}));
    const std::vector<double> t = npz.read("t").toDouble();
    QCOMPARE(t, std::vector<double>(c3.begin(), c3.end()));
    QCOMPARE(npz.read("row").toDouble(), (std::vector<double>{7, 8, 9}));
    QCOMPARE(npz.read("col").toDouble(), (std::vector<double>{7, 8, 9}));
    QVERIFY(npz.read("empty").toDouble().empty());
  }
  // A large member (huge-page buffer) read back exactly, stored and deflated, through
  // read() and the raw data() view.
  void largeMembersExact() {
    TempDir tmp;
    std::vector<float> v(1081 * 1200);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.5F + static_cast<float>(i % 7919) * 1e-3F;
    const std::string member = npy<float>("<f4", {1081, 1200}, v);
    writeNpz(tmp / "s.npz", {{"r", member}}, true);
    writeNpz(tmp / "d.npz", {{"r", member}});
    for (const char* file : {"s.npz", "d.npz"}) {
      const NpyArray a = NpzReader(tmp / file).read("r");
      QCOMPARE(a.shape(), (std::vector<std::size_t>{1081, 1200}));
      QCOMPARE(a.byteSize(), v.size() * sizeof(float));
      QVERIFY(std::memcmp(a.data(), v.data(), a.byteSize()) == 0);
      QVERIFY(a.toFloat() == v);
    }
  }
  void everyDtypeAndByteOrder() {
    TempDir tmp;
    const std::string be16("\x01\x02", 2);  // big-endian int16 258
    writeNpz(tmp / "d.npz",
             {{"f8", npy<double>("<f8", {2}, {1.5, -2.25})},
              {"f4", npy<float>("<f4", {2}, {0.5F, 3.0F})},
              {"i2", npy<std::int16_t>("<i2", {2}, {-7, 300})},
              {"i8", npy<std::int64_t>("<i8", {1}, {1LL << 40})},
              {"u2", npy<std::uint16_t>("<u2", {2}, {65535, 2})},
              {"u1", npy<std::uint8_t>("|u1", {3}, {0, 128, 255})},
              {"b1", npy<std::uint8_t>("|b1", {2}, {1, 0})},
              {"be", npyBytes(">i2", {1}, be16)},
              {"s", npyScalar(4.75)}},
             true);
    const NpzReader npz(tmp / "d.npz");
    QCOMPARE(npz.read("f8").toDouble(), (std::vector<double>{1.5, -2.25}));
    QCOMPARE(npz.read("f4").toFloat(), (std::vector<float>{0.5F, 3.0F}));
    QCOMPARE(npz.read("i2").toDouble(), (std::vector<double>{-7, 300}));
    QCOMPARE(npz.read("i8").toDouble(), (std::vector<double>{1099511627776.0}));
    QCOMPARE(npz.read("u2").toDouble(), (std::vector<double>{65535, 2}));
    QCOMPARE(npz.read("u1").toDouble(), (std::vector<double>{0, 128, 255}));
    QCOMPARE(npz.read("b1").toDouble(), (std::vector<double>{1, 0}));
    QCOMPARE(npz.read("be").toDouble(), (std::vector<double>{258}));
    QCOMPARE(npz.read("s").scalar(), 4.75);
    QVERIFY(npz.read("s").shape().empty());
  }
  void headerErrorsNameTheArray() {
    TempDir tmp;
    writeNpz(tmp / "bad.npz", {{"dtype", npyBytes("<c16", {1}, std::string(16, '\0'))},
                               {"magic", std::string("NOTNUMPY")},
                               {"short", npy<double>("<f8", {4}, {1, 2, 3, 4}).substr(0, 128 + 12)},
                               {"dict", std::string("\x93NUMPY\x01\x00\x0a\x00{'descr'  ", 20)},
                               {"ok", npy<double>("<f8", {2, 2}, {1, 2, 3, 4})}});
    const NpzReader npz(tmp / "bad.npz");
    PFSLAM_EXPECT_DATA_ERROR(npz.read("dtype"), "bad.npz", "'dtype'", "unsupported dtype '<c16'");
    PFSLAM_EXPECT_DATA_ERROR(npz.read("magic"), "'magic'", "magic");
    PFSLAM_EXPECT_DATA_ERROR(npz.read("short"), "'short'", "truncated data", "32 bytes");
    PFSLAM_EXPECT_DATA_ERROR(npz.read("dict"), "'dict'", "npy header");
    PFSLAM_EXPECT_DATA_ERROR(npz.read("absent"), "'absent'", "not in the archive");
    const NpyArray ok = npz.read("ok");
    PFSLAM_EXPECT_DATA_ERROR(ok.requireShape({3, -1}), "'ok'", "expected shape (3, N)", "(2, 2)");
    PFSLAM_EXPECT_DATA_ERROR(ok.requireType({NpyType::Int16}), "'ok'", "expected dtype int16",
                             "float64");
    PFSLAM_EXPECT_DATA_ERROR(ok.scalar(), "expected a scalar");
  }
  void truncatedArchivesAreErrors() {
    TempDir tmp;
    std::vector<double> big(20000);
    for (std::size_t i = 0; i < big.size(); ++i) big[i] = std::sin(0.01 * i);
    writeNpz(tmp / "full.npz", {{"x", npy<double>("<f8", {big.size()}, big)}});
    const std::string bytes = readBytes(tmp / "full.npz");
    for (std::size_t cut : {std::size_t(0), std::size_t(30), bytes.size() / 3, bytes.size() - 30}) {
      writeText(tmp / "cut.npz", bytes.substr(0, cut));
      const std::string msg = dataErrorOf([&] { NpzReader(tmp / "cut.npz").read("x"); });
      QVERIFY2(msg.find("cut.npz") != std::string::npos, msg.c_str());
    }
    std::string flipped = bytes;
    flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x5a);
    writeText(tmp / "flip.npz", flipped);
    PFSLAM_EXPECT_DATA_ERROR(NpzReader(tmp / "flip.npz").read("x"), "flip.npz", "'x'");
    // A flipped data byte of a stored member: the CRC check catches it.
    writeNpz(tmp / "stored.npz", {{"x", npy<double>("<f8", {big.size()}, big)}}, true);
    std::string stored = readBytes(tmp / "stored.npz");
    stored[stored.size() / 2] = static_cast<char>(stored[stored.size() / 2] ^ 0x5a);
    writeText(tmp / "sflip.npz", stored);
    PFSLAM_EXPECT_DATA_ERROR(NpzReader(tmp / "sflip.npz").read("x"), "sflip.npz", "'x'", "CRC");
    PFSLAM_EXPECT_DATA_ERROR(NpzReader(tmp / "none.npz"), "none.npz", "no such file");
  }
};

QTEST_GUILESS_MAIN(TestNpzReader)
#include "test_npz_reader.moc"
