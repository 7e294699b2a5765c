// UnpackLimit (core/io/unpack_limit.h): gzip and bzip2 streams and npz members that
// would unpack far beyond their compressed size are refused while decompressing, with
// a DataError naming the file and the limit; genuine files and explicit overrides pass.
#include <bzlib.h>
#include <zlib.h>

#include <QtTest>

#include "io/compressed_file.h"
#include "io/npz_reader.h"
#include "io/unpack_limit.h"
#include "io_test_util.h"
#include "npz_test_writer.h"
#include "support/temp_dir.h"

using namespace pfslam;

namespace {

constexpr std::size_t kBomb = std::size_t{72} << 20;  // 72 MiB of zeros, ~70 kB packed

std::string gzipOf(const std::string& s) {
  std::string out(compressBound(s.size()) + 32, '\0');
  z_stream zs{};
  deflateInit2(&zs, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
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
  unsigned n = static_cast<unsigned>(s.size() + s.size() / 100 + 600);  // bzip2 bound
  std::string out(n, '\0');
  BZ2_bzBuffToBuffCompress(out.data(), &n, const_cast<char*>(s.data()),
                           static_cast<unsigned>(s.size()), 9, 0, 0);
  out.resize(n);
  return out;
}

void writeBytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

// Restores the process-wide limit when a test changed it.
struct LimitGuard {
  UnpackLimit saved = unpackLimit();
  ~LimitGuard() { setUnpackLimit(saved); }
};

}  // namespace

class TestUnpackLimit : public QObject {
  Q_OBJECT

 private slots:
  void capIsRelativeWithAFloor() {
    const UnpackLimit l;
    QCOMPARE(l.capFor(0), l.floorBytes);
    QCOMPARE(l.capFor(10u << 20), std::size_t(500u << 20));  // 50 × 10 MiB
    UnpackLimit off;
    off.ratio = 0.0;
    QCOMPARE(off.capFor(1), std::numeric_limits<std::size_t>::max());
  }

  void gzipAndBzip2BombsAreRefused() {
    test::TempDir tmp;
    const std::string zeros(kBomb, '\0');
    writeBytes(tmp / "bomb.clf.gz", gzipOf(zeros));
    writeBytes(tmp / "bomb.clf.bz2", bzip2Of(zeros));
    QVERIFY(std::filesystem::file_size(tmp / "bomb.clf.gz") < (1u << 20));
    PFSLAM_EXPECT_DATA_ERROR(readDecompressed(tmp / "bomb.clf.gz"), "bomb.clf.gz",
                             "unpacks to more than 67108864 bytes", "--max-unpack-ratio");
    PFSLAM_EXPECT_DATA_ERROR(readDecompressed(tmp / "bomb.clf.bz2"), "bomb.clf.bz2",
                             "unpacks to more than", "PFSLAM_MAX_UNPACK_RATIO");
  }

  void overrideLetsAGenuineLargeRatioThrough() {
    LimitGuard guard;
    test::TempDir tmp;
    const std::string zeros(kBomb, '\0');
    writeBytes(tmp / "zeros.gz", gzipOf(zeros));
    UnpackLimit l;
    l.ratio = 0.0;  // no limit
    setUnpackLimit(l);
    QCOMPARE(readDecompressed(tmp / "zeros.gz").size(), kBomb);
  }

  void ordinaryCompressedTextPasses() {
    test::TempDir tmp;
    std::string text;
    for (int i = 0; i < 200000; ++i) text += "ODOM " + std::to_string(i) + " 0 0 0 0 0\n";
    writeBytes(tmp / "log.gz", gzipOf(text));
    writeBytes(tmp / "log.bz2", bzip2Of(text));
    QCOMPARE(readDecompressed(tmp / "log.gz"), text);
    QCOMPARE(readDecompressed(tmp / "log.bz2"), text);
  }

  // Uncompressed files are read whole at their size, and a peek stops at its byte count,
  // across the 64 KiB read steps (empty, one byte, one past a step, a few megabytes).
  void plainFilesAreReadWholeOrUpToThePeek() {
    test::TempDir tmp;
    for (const std::size_t size :
         {std::size_t{0}, std::size_t{1}, std::size_t{65537}, std::size_t{3} << 20}) {
      std::string text(size, 'x');
      for (std::size_t i = 0; i < size; ++i) text[i] = char('a' + i % 26);
      writeBytes(tmp / "log.clf", text);
      QCOMPARE(readDecompressed(tmp / "log.clf"), text);
      QCOMPARE(peekDecompressed(tmp / "log.clf", 4096), text.substr(0, 4096));
      QCOMPARE(peekDecompressed(tmp / "log.clf", 70000), text.substr(0, 70000));
    }
  }

  void npzMemberBombIsRefusedBeforeAllocating() {
    test::TempDir tmp;
    const std::string member = test::npyBytes("<f8", {kBomb / 8}, std::string(kBomb, '\0'));
    test::writeNpz(tmp / "bomb.npz", {{"ranges", member}});
    QVERIFY(std::filesystem::file_size(tmp / "bomb.npz") < (1u << 20));
    const NpzReader reader(tmp / "bomb.npz");
    PFSLAM_EXPECT_DATA_ERROR(reader.read("ranges"), "bomb.npz", "array 'ranges'", "declared size",
                             "unpacks to more than");
  }
};

QTEST_APPLESS_MAIN(TestUnpackLimit)
#include "test_unpack_limit.moc"
