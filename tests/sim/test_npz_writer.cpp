// NpzWriter: .npy headers as NumPy writes them; arrays read back by the npz reader.
#include <QtTest>

#include "common/error.h"
#include "io/npz_reader.h"
#include "io/npz_writer.h"
#include "support/temp_dir.h"

using namespace pfslam;

class TestNpzWriter : public QObject {
  Q_OBJECT

 private slots:
  void headerFormat() {
    const std::string h = npyHeader("<f8", false, {4, 4956});
    QCOMPARE(h.size() % 64, std::size_t{0});
    QCOMPARE(h.substr(0, 6), std::string("\x93NUMPY", 6));
    QCOMPARE(static_cast<int>(h[6]), 1);
    QCOMPARE(static_cast<int>(h[7]), 0);
    const std::size_t len =
        static_cast<unsigned char>(h[8]) | (static_cast<unsigned char>(h[9]) << 8);
    QCOMPARE(len + 10, h.size());
    QVERIFY(h.find("{'descr': '<f8', 'fortran_order': False, 'shape': (4, 4956), }") == 10);
    QCOMPARE(h.back(), '\n');
    QVERIFY(npyHeader("<i2", true, {7}).find("'fortran_order': True, 'shape': (7,), }") !=
            std::string::npos);
    QVERIFY(npyHeader("<f8", false, {}).find("'shape': (), }") != std::string::npos);
  }

  void roundTrip() {
    test::TempDir dir;
    NpzWriter w;
    w.addFloat64("a", {1.5, -2.25, 3.0, 4.0, 5.0, 6.0}, {2, 3});
    w.addFloat32("b", {0.25F, 7.0F}, {2});
    w.addInt16("c", {1, 2, 3, 4, 5, 6}, {2, 3}, true);  // Fortran: (0,0) (1,0) (0,1) …
    w.addScalar("s", -0.75);
    w.write(dir / "x.npz");
    const NpzReader r(dir / "x.npz");
    QCOMPARE(r.names(), (std::vector<std::string>{"a", "b", "c", "s"}));
    QCOMPARE(r.read("a").toDouble(), (std::vector<double>{1.5, -2.25, 3.0, 4.0, 5.0, 6.0}));
    QCOMPARE(r.read("b").type(), NpyType::Float32);
    QCOMPARE(r.read("b").toFloat(), (std::vector<float>{0.25F, 7.0F}));
    const NpyArray c = r.read("c");
    QCOMPARE(c.type(), NpyType::Int16);
    QCOMPARE(c.toDouble(), (std::vector<double>{1, 3, 5, 2, 4, 6}));  // C order
    QCOMPARE(r.read("s").scalar(), -0.75);
    QVERIFY(r.read("s").shape().empty());
  }

  void rejectsShapeMismatchAndBadFolder() {
    NpzWriter w;
    QVERIFY_THROWS_EXCEPTION(Error, w.addFloat64("a", {1.0, 2.0}, {3}));
    w.addScalar("s", 1.0);
    QVERIFY_THROWS_EXCEPTION(Error, w.write("/proc/pfslam-no-such-dir/x.npz"));
  }

  void overwritesAtomically() {
    test::TempDir dir;
    NpzWriter a, b;
    a.addScalar("v", 1.0);
    b.addScalar("v", 2.0);
    a.write(dir / "v.npz");
    b.write(dir / "v.npz");
    QCOMPARE(NpzReader(dir / "v.npz").read("v").scalar(), 2.0);
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
    QCOMPARE(files, std::size_t{1});  // no temporary left behind
  }
};

QTEST_GUILESS_MAIN(TestNpzWriter)
#include "test_npz_writer.moc"
